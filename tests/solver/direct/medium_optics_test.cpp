// MediumOptics: from stored soot / extinction frames through SootOptics, vacuum, emission.
#include "solver/direct/medium_optics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "solver/optics/thermal.h"

using namespace vst;
using namespace vst::direct;

TEST(MediumOptics, FixedModelFromSootDensity) {
  MediumSettings s;
  s.type = MediumSettings::Type::Grid;
  s.quantity = MediumSettings::Quantity::SootDensity;
  s.mass_extinction = 8700;
  s.albedo = 0.3;
  s.asymmetry = 0.6;
  const optics::BandSet bands = optics::BandSet::rgb();
  const optics::SootOptics soot(s, bands);
  const std::vector<double> rho = {0.0, 1e-4, 3e-5};
  const MediumOptics m = MediumOptics::from_stored(rho, soot, bands);
  ASSERT_EQ(m.num_tets(), 3u);
  ASSERT_EQ(m.num_bands(), 3);
  EXPECT_FALSE(m.is_vacuum());
  EXPECT_TRUE(m.scatters());
  EXPECT_FALSE(m.emits());  // photometric bands: room-temperature soot emits nothing visible
  for (int b = 0; b < 3; ++b) {
    EXPECT_EQ(m.extinction(0, b), 0.0);
    EXPECT_NEAR(m.extinction(1, b), 8700 * 1e-4, 1e-12);
    EXPECT_NEAR(m.kappa(2, b), 0.7 * 8700 * 3e-5, 1e-12);
    EXPECT_NEAR(m.sigma_s(2, b), 0.3 * 8700 * 3e-5, 1e-12);
    EXPECT_NEAR(m.phase(b).mean_cosine(), 0.6, 1e-12);
    EXPECT_EQ(m.extinction_row(1)[b], m.extinction(1, b));
  }
}

TEST(MediumOptics, MeshFileExtinctionFrameAndGreyEmission) {
  mesh::MeshFile file;
  file.mesh.tets.resize(2, {0, 1, 2, 3});
  file.medium_quantity = MediumSettings::Quantity::Extinction;
  file.medium_frames = {{0.5, 2.0}, {1.0, 1.0}};
  MediumSettings s;
  s.type = MediumSettings::Type::Grid;
  s.quantity = MediumSettings::Quantity::SootDensity;  // the file's quantity wins
  s.albedo = 0.25;
  s.temperature = 800;
  const optics::BandSet grey = optics::BandSet::grey();
  const MediumOptics m = MediumOptics::from_mesh_file(file, 0, s, grey);
  EXPECT_NEAR(m.extinction(0, 0), 0.5, 1e-12);
  EXPECT_NEAR(m.extinction(1, 0), 2.0, 1e-12);
  ASSERT_TRUE(m.emits());
  EXPECT_NEAR(m.emission(1, 0), 0.75 * 2.0 * optics::blackbody_radiance(800), 1e-9);
  s.type = MediumSettings::Type::None;
  EXPECT_TRUE(MediumOptics::from_mesh_file(file, 0, s, grey).is_vacuum());
}

TEST(MediumOptics, VacuumAndValidation) {
  const MediumOptics v = MediumOptics::vacuum(3);
  EXPECT_TRUE(v.is_vacuum());
  EXPECT_EQ(v.extinction(123, 2), 0.0);
  EXPECT_TRUE(v.phase(1).isotropic());
  std::vector<optics::PhaseFunction> one(1);
  EXPECT_THROW(MediumOptics(1, {1.0, -1.0}, {0.0, 0.0}, one), Error);  // negative kappa
  EXPECT_THROW(MediumOptics(1, {1.0}, {0.0, 0.0}, one), Error);        // sizes differ
}
