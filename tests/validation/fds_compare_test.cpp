// `vst compare` (validation/fds_compare*.h): the mapping of FDS's radiation fields onto tets and
// wall patches, and the exact isothermal equilibrium of FDS's corridor at t = 0 (gas and walls
// at 20 C, openings at ambient): G = 4 sigma T^4 in every tet and E = sigma T^4 on every wall,
// whatever kappa is (Modest, Radiative Heat Transfer, 3rd ed., sec. 1.6: the radiation field
// inside an isothermal enclosure is blackbody radiation).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "mesh/fds/smv.h"
#include "mesh/field/tet_walker.h"
#include "mesh/stage/mesh_stage.h"
#include "solver/dom/angular_set.h"
#include "solver/dom/dom_solver.h"
#include "solver/optics/thermal.h"
#include "solver/zone/zone_solver.h"
#include "validation/fds_compare.h"

namespace fc = vst::validation::fds_compare;
namespace fs = std::filesystem;

namespace {

const std::string kRun = std::string(VST_SHARED_DIR) + "/fds/corridor_100kw_rad/corridor_100kw_rad.smv";
const fs::path kCase = fs::path(VST_SOURCE_DIR) / "cases/fds_compare/case.toml";

const fc::FdsRadiation& run() {
  static const fc::FdsRadiation f = fc::load_fds_radiation(vst::mesh::fds::read_smv(kRun));
  return f;
}

// One tet with the given vertices (positively oriented), no connectivity needed for sampling.
vst::mesh::TetMesh one_tet(const std::array<glm::dvec3, 4>& v) {
  vst::mesh::TetMesh m;
  m.points.assign(v.begin(), v.end());
  m.tets.push_back({0, 1, 2, 3});
  return m;
}

}  // namespace

TEST(FdsCompareMapping, ReadsTheRunsRadiationFieldsWithoutTheGhostLayer) {
  const fc::FdsRadiation& f = run();
  ASSERT_EQ(f.nx(), 50);
  ASSERT_EQ(f.ny(), 12);
  ASSERT_EQ(f.nz(), 24);
  ASSERT_EQ(f.times.size(), 4u);
  EXPECT_NEAR(f.times[2], 20.01, 0.01);
  // README reader-check table, FDS cell (21,7,17) = 0-based (20,6,16): x 2.0-2.1, y 0.6-0.7, z 1.6-1.7.
  const std::size_t c = f.index(20, 6, 16);
  EXPECT_NEAR(f.temperature[0][c], 20 + 273.15, 1e-4);
  EXPECT_NEAR(f.kappa[0][c], 0.108651, 1e-6);
  EXPECT_NEAR(f.G[0][c], 1675.01, 0.01);
  EXPECT_NEAR(f.temperature[1][c], 43.5446 + 273.15, 1e-3);
  EXPECT_NEAR(f.kappa[1][c], 0.150689, 1e-6);
  EXPECT_NEAR(f.G[1][c], 2653.66, 0.01);
  EXPECT_NEAR(f.kappa[3][c], 0.156195, 1e-6);
  EXPECT_NEAR(f.G[3][c], 2874.37, 0.01);
  const auto cell = f.cell_of({2.05, 0.65, 1.65});
  EXPECT_EQ(f.index(cell[0], cell[1], cell[2]), c);
  // The OBSTs are solid cells: the cabinet x 3.6-4.0, y 0-0.4, z 0-1.0.
  EXPECT_EQ(f.solid[f.index(37, 1, 5)], 1);
  EXPECT_EQ(f.solid[f.index(20, 6, 16)], 0);
}

TEST(FdsCompareMapping, ATetInsideOneCellGetsThatCellsValues) {
  const fc::FdsRadiation& f = run();
  const auto m = one_tet({glm::dvec3{2.01, 0.61, 1.61}, {2.09, 0.61, 1.61}, {2.01, 0.69, 1.61}, {2.01, 0.61, 1.69}});
  const fc::TetSamples s = fc::sample_tets(f, m);
  const std::size_t c = f.index(20, 6, 16);
  for (std::size_t frame = 0; frame < f.times.size(); ++frame) {
    EXPECT_DOUBLE_EQ(fc::tet_average(f, s, f.kappa[frame])[0], f.kappa[frame][c]);
    EXPECT_DOUBLE_EQ(fc::tet_average(f, s, f.temperature[frame])[0], f.temperature[frame][c]);
    EXPECT_DOUBLE_EQ(fc::tet_average(f, s, f.G[frame])[0], f.G[frame][c]);
  }
}

TEST(FdsCompareMapping, SamplePointsAreEqualVolumeCentroidsInsideTheTet) {
  const auto m = one_tet({glm::dvec3{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  const auto pts = fc::tet_sample_points(m, 0);
  glm::dvec3 mean{0};
  for (const auto& p : pts) {
    EXPECT_GT(p.x, 0);
    EXPECT_GT(p.y, 0);
    EXPECT_GT(p.z, 0);
    EXPECT_LT(p.x + p.y + p.z, 1);
    mean += p / double(pts.size());
  }
  // Equal-volume sub-tets: the mean of their centroids is the tet's centroid.
  EXPECT_NEAR(mean.x, 0.25, 1e-12);
  EXPECT_NEAR(mean.y, 0.25, 1e-12);
  EXPECT_NEAR(mean.z, 0.25, 1e-12);
  // A linear field is averaged exactly: the mean of x over the tet is 1/4, of x^2 is 1/10 (to
  // the sub-tet resolution).
  double x2 = 0;
  for (const auto& p : pts) x2 += p.x * p.x / double(pts.size());
  EXPECT_NEAR(x2, 0.1, 0.005);
}

TEST(FdsCompareMapping, BoundaryFileLookupFindsTheRightPatchAndValue) {
  const fc::FdsRadiation& f = run();
  // The x = 5 wall below y = 0.2: the first patch of each file, "50 50 0 2 0 24 -1 0 1". The
  // VST normal points out of the fluid (+x), FDS's ior into it (-1).
  const int p0 = fc::find_boundary_patch(f, f.wall_temperature, {5.0, 0.1, 1.0}, {1, 0, 0});
  ASSERT_EQ(p0, 0);
  EXPECT_EQ(f.wall_temperature.patches[0].ior, -1);
  EXPECT_NEAR(fc::boundary_value(f, f.wall_temperature, 0, p0, {5.0, 0.1, 1.0}), 20.0, 1e-4);
  // The doorway (OPEN) and the open x = 0 end have no wall patch.
  EXPECT_LT(fc::find_boundary_patch(f, f.wall_temperature, {5.0, 0.6, 1.0}, {1, 0, 0}), 0);
  EXPECT_LT(fc::find_boundary_patch(f, f.wall_temperature, {0.0, 0.6, 1.0}, {-1, 0, 0}), 0);
  // The wrong side of a plane is no match: the floor seen with a ceiling normal.
  EXPECT_LT(fc::find_boundary_patch(f, f.wall_temperature, {3.05, 0.65, 0.0}, {0, 0, 1}), 0);
  // The cabinet's top (z = 1.0) is an OBST face facing up (ior +3).
  const int pc = fc::find_boundary_patch(f, f.wall_temperature, {3.8, 0.2, 1.0}, {0, 0, -1});
  ASSERT_GE(pc, 0);
  EXPECT_EQ(f.wall_temperature.patches[std::size_t(pc)].ior, 3);
  EXPECT_GT(f.wall_temperature.patches[std::size_t(pc)].obst_index, 0);
  // Incident flux at t = 0 against the DEVC of the same points (README: ceiling x = 1.05,
  // floor x = 3.05, y = 0 wall x = 2.05): sigma T^4 at 20 C.
  struct Probe {
    const char* id;
    glm::dvec3 p, n;
  };
  for (const Probe& pr :
       {Probe{"QINC_CEIL_X105", {1.05, 0.65, 2.4}, {0, 0, 1}}, Probe{"QINC_FLOOR_X305", {3.05, 0.65, 0.0}, {0, 0, -1}},
        Probe{"QINC_WALL_X205", {2.05, 0.0, 1.2}, {0, -1, 0}}}) {
    const fc::DevcSeries* d = f.find_devc(pr.id);
    ASSERT_NE(d, nullptr) << pr.id;
    const int p = fc::find_boundary_patch(f, f.incident_flux, pr.p, pr.n);
    ASSERT_GE(p, 0) << pr.id;
    EXPECT_NEAR(1e3 * fc::boundary_value(f, f.incident_flux, f.flux_frame[0], p, pr.p), d->at(0.0), 1e-4 * d->at(0.0))
        << pr.id;
  }
  // At 30 s the ceiling above the fire (hot layer) sees far more than the floor far from it.
  const int pceil = fc::find_boundary_patch(f, f.incident_flux, {1.05, 0.65, 2.4}, {0, 0, 1});
  const int pfloor = fc::find_boundary_patch(f, f.incident_flux, {4.5, 0.65, 0.0}, {0, 0, -1});
  EXPECT_GT(fc::boundary_value(f, f.incident_flux, f.flux_frame[3], pceil, {1.05, 0.65, 2.4}),
            2 * fc::boundary_value(f, f.incident_flux, f.flux_frame[3], pfloor, {4.5, 0.65, 0.0}));
}

TEST(FdsCompareMapping, LayerHeightFollowsTheTemperatureProfile) {
  const fc::FdsRadiation& f = run();
  double z = 0, top = 0, bottom = 0;
  fc::layer_height(f, 0, z, top, bottom);
  EXPECT_FALSE(std::isfinite(z));  // isothermal at t = 0
  fc::layer_height(f, 3, z, top, bottom);
  ASSERT_TRUE(std::isfinite(z));
  EXPECT_GT(top, bottom + 20);
  EXPECT_GT(z, 0.2);
  EXPECT_LT(z, 2.3);
}

// Frame 0 of the comparison case on a coarse mesh: VST's G and wall flux against the exact
// blackbody values, for the FDS kappa and for a kappa that varies 100-fold along the corridor.
class FdsCompareEquilibrium : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    c_ = new vst::Case(vst::mesh::load_stage_case(kCase,
                                                  {"mesh.max_tet_volume=0.1", "mesh.patch_size=0.8", "solver.zone_size=0.8",
                                                   "solver.rays_per_zone=400", "solver.quadrature=\"S8\""}));
    file_ = new vst::mesh::MeshFile(vst::mesh::build_mesh(*c_));
  }
  static void TearDownTestSuite() {
    delete file_;
    delete c_;
  }
  static fc::FrameFields frame0(bool vary_kappa) {
    const fc::TetSamples s = fc::sample_tets(run(), file_->mesh);
    const auto faces = fc::match_boundary_faces(run(), file_->mesh);
    fc::FrameFields ff = fc::map_frame(run(), s, faces, *file_, *c_, 0);
    if (vary_kappa)
      for (std::size_t t = 0; t < ff.kappa.size(); ++t) {
        const double scale = std::pow(10.0, 2.0 * file_->mesh.tet_centroid(t).x / 5.0 - 1.0);  // 0.1 .. 10
        ff.kappa[t] *= scale;
        ff.emission[t] *= scale;
      }
    return ff;
  }
  static void expect_blackbody(const std::vector<double>& G, const std::vector<double>& E, const vst::mesh::TetMesh& m,
                               const std::vector<std::uint8_t>& open, double tol, const char* what) {
    const double sT4 = vst::optics::kStefanBoltzmann * std::pow(293.15, 4);
    double worst_g = 0, worst_e = 0;
    for (double g : G) worst_g = std::max(worst_g, std::abs(g / (4 * sT4) - 1));
    for (std::size_t p = 0; p < m.patches.size(); ++p)
      if (!open[p]) worst_e = std::max(worst_e, std::abs(E[p] / sT4 - 1));
    EXPECT_LT(worst_g, tol) << what << ": max |G / 4 sigma T^4 - 1|";
    EXPECT_LT(worst_e, tol) << what << ": max |E / sigma T^4 - 1|";
  }
  static vst::Case* c_;
  static vst::mesh::MeshFile* file_;
};
vst::Case* FdsCompareEquilibrium::c_ = nullptr;
vst::mesh::MeshFile* FdsCompareEquilibrium::file_ = nullptr;

TEST_F(FdsCompareEquilibrium, FrameZeroIsIsothermalAt20C) {
  const fc::FrameFields ff = frame0(false);
  EXPECT_EQ(ff.fallback_faces, 0u);
  for (double T : ff.temperature) EXPECT_NEAR(T, 293.15, 1e-9);
  for (std::size_t p = 0; p < ff.wall_temperature.size(); ++p)
    if (std::isfinite(ff.wall_temperature[p])) { EXPECT_NEAR(ff.wall_temperature[p], 293.15, 1e-4); }
}

TEST_F(FdsCompareEquilibrium, DiscreteOrdinatesGiveBlackbodyRadiationWhateverKappa) {
  const vst::mesh::TetWalker walker(file_->mesh);
  for (bool vary : {false, true}) {
    const fc::FrameFields ff = frame0(vary);
    const fc::FrameTransport ft(*c_, *file_, walker, ff);
    // S8: its half-range moment is exact on the corridor's axis-aligned walls (angular_set.h),
    // so wall emission J / H_in is J / pi and the equilibrium holds to the solver tolerance.
    const fc::MethodResult r = fc::solve_method("dom", *c_, ft.problem);
    expect_blackbody(r.G, r.q_inc, file_->mesh, ft.problem.open, 1e-6, vary ? "dom, kappa 0.1..10 x FDS" : "dom");
  }
}

TEST_F(FdsCompareEquilibrium, ZoneMethodGivesBlackbodyRadiationWhateverKappa) {
  const vst::mesh::TetWalker walker(file_->mesh);
  for (bool vary : {false, true}) {
    const fc::FrameFields ff = frame0(vary);
    const fc::FrameTransport ft(*c_, *file_, walker, ff);
    // Per-zone G (no final gather): exact, since the smoothed exchange areas conserve and are
    // reciprocal (Hottel & Sarofim ch. 14).
    vst::zone::ZoneSettings s = vst::zone::zone_settings(c_->solver);
    s.tet_gather = false;
    const auto zr = vst::zone::solve_zone(ft.problem, s);
    expect_blackbody(zr.frame.tet_fluence, zr.frame.patch_irradiance, file_->mesh, ft.problem.open, 1e-6,
                     vary ? "zone, kappa 0.1..10 x FDS" : "zone");
    // With the per-tet gather (the comparison's setting) the walls stay exact and the gas's
    // mean is exact; single tets carry the gather's Monte Carlo scatter.
    const fc::MethodResult r = fc::solve_method("zone", *c_, ft.problem);
    const double sT4 = vst::optics::kStefanBoltzmann * std::pow(293.15, 4);
    double GV = 0, V = 0;
    for (std::size_t t = 0; t < r.G.size(); ++t) {
      GV += r.G[t] * file_->mesh.tet_volume(t);
      V += file_->mesh.tet_volume(t);
    }
    if (!vary) { EXPECT_NEAR(GV / V / (4 * sT4), 1.0, 1e-6) << "zone (gathered): volume mean of G"; }
    for (std::size_t p = 0; p < r.q_inc.size(); ++p) {
      if (!ft.problem.open[p]) { EXPECT_NEAR(r.q_inc[p] / sT4, 1.0, 1e-6) << "patch " << p; }
    }
  }
}

TEST_F(FdsCompareEquilibrium, TheComparisonAtZeroSecondsAgreesWithFdsEverywhere) {
  fc::CompareOptions o;
  o.methods = {"dom"};
  o.frame = 0;
  const fc::CompareResult r = fc::run_compare(*c_, o);
  ASSERT_EQ(r.frames.size(), 1u);
  // FDS's own G at t = 0 is 4 sigma T^4 = 1.67501 kW/m^2 (float32); VST agrees to that.
  for (const auto& s : r.frames[0].gas) {
    if (s.count == 0) continue;
    EXPECT_LT(std::abs(s.mean_rel), 1e-4) << s.region;
    EXPECT_LT(s.rms_rel, 1e-4) << s.region;
  }
  for (const auto& s : r.frames[0].walls) {
    if (s.count == 0) continue;
    EXPECT_LT(s.rms_rel, 1e-4) << s.region;
  }
  EXPECT_NEAR(r.frames[0].method_G_at_devc[0], r.frames[0].devc_G, 1e-4 * r.frames[0].devc_G);
}

TEST(FdsCompareMapping, FlameCellsSitOverTheBurnerAndCarryTheHeatRelease) {
  const fc::FdsRadiation& f = run();
  ASSERT_EQ(f.hrrpuv.size(), f.times.size());
  EXPECT_NEAR(f.radiative_fraction, 0.29, 1e-9);  // the run's .out: "Prescribed Radiative Fraction 0.290"
  EXPECT_EQ(f.angles, 112);
  // dom_fds uses FDS104: the same 112 directions FDS printed for NUMBER_RADIATION_ANGLES=104.
  EXPECT_EQ(vst::dom::make_angular_set("FDS104").size(), std::size_t(f.angles));
  double C = 0;
  std::size_t n = 0;
  EXPECT_TRUE(fc::flame_correction(f, 0, C, n).size() == f.num_cells());
  EXPECT_EQ(n, 0u);  // no fire at t = 0
  EXPECT_EQ(C, 1.0);
  const std::vector<double> m = fc::flame_correction(f, 3, C, n);
  ASSERT_GT(n, 10u);
  EXPECT_GT(C, 1.0);
  double QV = 0;
  for (int k = 0; k < f.nz(); ++k)
    for (int j = 0; j < f.ny(); ++j)
      for (int i = 0; i < f.nx(); ++i) {
        const std::size_t c = f.index(i, j, k);
        QV += f.hrrpuv[3][c] * 1e-3;  // 0.1 m cells
        if (m[c] == 1.0) continue;
        // Flame cells: above the burner (x 0.8-1.3, y 0.4-0.9), leaning at most a metre.
        EXPECT_LT(f.x[std::size_t(i)], 2.3) << i << " " << j << " " << k;
        EXPECT_EQ(m[c], C);
      }
  const fc::DevcSeries* hrr = fc::find_series(f.hrr, "HRR");
  ASSERT_NE(hrr, nullptr);
  EXPECT_NEAR(QV, hrr->at(f.times[3]), 1e-6 * QV);  // rescaled to the HRR
  EXPECT_NEAR(hrr->at(f.times[3]), 100e3, 10e3);    // the 100 kW burner
}
