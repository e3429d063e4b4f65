// The whole mesh stage on the reference corridor and on a smoke layer from a grid file.
#include "mesh/stage/mesh_stage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <glm/geometric.hpp>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "mesh/io/grid_file.h"

using namespace vst;
namespace fs = std::filesystem;

namespace {
const fs::path kCorridor = fs::path(VST_SOURCE_DIR) / "cases/corridor/case.toml";
// 5 x 1.2 x 2.4 minus BEAM 0.2x1.2x0.3, CABINET 0.4x0.4x1.0, LUMINAIRE_1 0.2x0.4x0.1, EXIT_SIGN 0.05x0.5x0.2.
constexpr double kCorridorVolume = 14.4 - 0.072 - 0.16 - 0.008 - 0.005;

double region_area(const mesh::TetMesh& m, int region) {
  double a = 0;
  for (const auto& p : m.patches)
    if (p.region == region) a += p.area;
  return a;
}
}  // namespace

TEST(MeshStage, CorridorMeshesWithExactVolumeAndRegions) {
  const Case c = load_case(kCorridor);
  const mesh::MeshFile f = mesh::build_mesh(c);
  const auto& m = f.mesh;
  mesh::validate_topology(m);
  EXPECT_NEAR(f.stats.tet_volume_sum, kCorridorVolume, 1e-9 * kCorridorVolume);
  EXPECT_NEAR(f.stats.fluid_volume_exact, kCorridorVolume, 1e-12 * kCorridorVolume);
  EXPECT_LT(f.stats.area_rel_error, 1e-9);
  EXPECT_GT(f.stats.min_dihedral_deg, 1.0);
  EXPECT_LE(f.stats.max_tet_volume, c.mesh.max_tet_volume * (1 + 1e-9));
  // Regions keep their exact areas: sign 0.5 x 0.2, open end 1.2 x 2.4, doorway 0.9 x 2.0.
  EXPECT_NEAR(region_area(m, 0), 0.10, 1e-12);
  EXPECT_NEAR(region_area(m, 1), 1.2 * 2.4, 1e-12);
  EXPECT_NEAR(region_area(m, 2), 0.9 * 2.0, 1e-12);
  EXPECT_NEAR(region_area(m, 3), 0.2 * 0.4, 1e-12);
  // The sign faces the corridor (-x); openings are open materials.
  for (const auto& p : m.patches) {
    if (p.region == 0) {
      EXPECT_NEAR(glm::dot(p.normal, glm::dvec3(1, 0, 0)), 1.0, 1e-12);  // out of the fluid = +x
    }
    if (p.region == 1) { EXPECT_TRUE(c.materials[p.material].open); }
  }
  // Homogeneous medium: one frame, the case's value in every tet.
  ASSERT_EQ(f.medium_frames.size(), 1u);
  for (double v : f.medium_frames[0]) ASSERT_EQ(v, 4e-5);
  EXPECT_NE(f.provenance.at("left_out").find("homogeneous"), std::string::npos);
}

TEST(MeshStage, SmokeLayerFromGridFileRefinesAndConserves) {
  // A hot smoke layer (z > 1.5 m) over clear air: refinement must follow the smoke, and the
  // mapped field must conserve the volume integral.
  const fs::path d = fs::temp_directory_path() / ("vst_stage_" + std::to_string(::getpid()));
  fs::create_directories(d);
  mesh::GridField g;
  for (int i = 0; i <= 20; ++i) g.x.push_back(0.1 * i);
  for (int j = 0; j <= 10; ++j) g.y.push_back(0.1 * j);
  for (int k = 0; k <= 10; ++k) g.z.push_back(0.2 * k);
  g.times = {0.0, 10.0};
  for (double t : g.times) {
    std::vector<double> f(g.num_cells());
    for (int k = 0; k < 10; ++k)
      for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 20; ++i) f[g.index(i, j, k)] = (k >= 8 ? 2e-4 : 0.0) * (1 + 0.1 * t) * (1 + 0.5 * std::sin(i));
    g.frames.push_back(f);
  }
  mesh::write_grid_file(d / "smoke.h5", g);
  const std::string text = R"(schema = 1
[mesh]
max_tet_volume = 0.02
max_cell_tau = 0.3
min_edge = 0.1
[[enclosure]]
min = [0, 0, 0]
max = [2, 1, 2]
[medium]
type = "grid"
file = "smoke.h5"
)";
  { std::ofstream(d / "case.toml") << text; }
  const Case c = load_case(d / "case.toml");
  const mesh::MeshFile f = mesh::build_mesh(c);
  ASSERT_EQ(f.medium_frames.size(), 2u);
  double upper_max = 0, lower_max = 0;
  for (std::size_t t = 0; t < f.mesh.num_tets(); ++t) {
    double& m = f.mesh.tet_centroid(t).z > 1.7 ? upper_max : lower_max;
    m = std::max(m, f.mesh.tet_volume(t));
  }
  EXPECT_LT(upper_max, 0.25 * lower_max) << "the smoke layer is not refined";
  for (std::size_t fr = 0; fr < 2; ++fr) {
    double tets = 0, grid = 0;
    for (std::size_t t = 0; t < f.mesh.num_tets(); ++t) tets += f.medium_frames[fr][t] * f.mesh.tet_volume(t);
    for (std::size_t cidx = 0; cidx < g.num_cells(); ++cidx) grid += g.frames[fr][cidx] * 0.1 * 0.1 * 0.2;
    EXPECT_NEAR(tets, grid, 1e-9 * grid) << "frame " << fr;
  }
}

TEST(MeshStage, CorridorWithGradedMediumRefinesWithoutTetGenFailure) {
  // Regression: medium refinement through TetGen's callback on the corridor (a thin sign
  // plate, a flush cabinet) once forced splits of tets TetGen must leave alone and aborted in
  // insphere_s(). A smoke layer under the ceiling over the whole corridor.
  const fs::path d = fs::temp_directory_path() / ("vst_stage_cor_" + std::to_string(::getpid()));
  fs::create_directories(d);
  mesh::GridField g;
  for (int i = 0; i <= 50; ++i) g.x.push_back(0.1 * i);
  for (int j = 0; j <= 12; ++j) g.y.push_back(0.1 * j);
  for (int k = 0; k <= 24; ++k) g.z.push_back(0.1 * k);
  g.times = {0.0};
  g.frames.assign(1, std::vector<double>(g.num_cells(), 0.0));
  for (int k = 16; k < 24; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 50; ++i) g.frames[0][g.index(i, j, k)] = 1.2e-4;
  mesh::write_grid_file(d / "smoke.h5", g);
  // The corridor case with its homogeneous medium swapped for the grid file.
  std::ifstream in(kCorridor);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& from, const std::string& to) {
    for (std::size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
  };
  replace("type = \"homogeneous\"", "type = \"grid\"\nfile = \"smoke.h5\"");
  replace("value = 4.0e-5", "# value");
  replace("../../../shared", std::string(VST_SHARED_DIR));
  { std::ofstream(d / "case.toml") << text; }
  const Case c = load_case(d / "case.toml");
  const mesh::MeshFile f = mesh::build_mesh(c);
  EXPECT_NEAR(f.stats.tet_volume_sum, kCorridorVolume, 1e-9 * kCorridorVolume);
  double upper = 0, lower = 0;
  for (std::size_t t = 0; t < f.mesh.num_tets(); ++t) {
    double& m = f.mesh.tet_centroid(t).z > 1.8 ? upper : lower;
    m = std::max(m, f.mesh.tet_volume(t));
  }
  EXPECT_LT(upper, lower) << "the smoke layer is not refined";
}

// The mesh is a function of the case alone: every call in one process gives the same mesh
// (the exact booleans' triangle order depends on the heap, and TetGen's mesh on its input
// order: the corridor gave 17,769 tets in the first call and 18,020 in later ones), and so
// does a caller that left flush-to-zero, denormals-are-zero and round-towards-zero in MXCSR
// (what some SIMD libraries set), which gets its control word back.
TEST(MeshStage, MeshIsTheSameInEveryCallAndFloatingPointMode) {
  const Case c = load_case(kCorridor);
  const mesh::MeshFile reference = mesh::build_mesh(c);
  auto expect_same = [&](const mesh::MeshFile& again) {
    ASSERT_EQ(again.mesh.num_tets(), reference.mesh.num_tets());
    ASSERT_EQ(again.mesh.points.size(), reference.mesh.points.size());
    for (std::size_t i = 0; i < reference.mesh.points.size(); ++i)
      ASSERT_EQ(again.mesh.points[i], reference.mesh.points[i]) << i;
    for (std::size_t t = 0; t < reference.mesh.num_tets(); ++t) ASSERT_EQ(again.mesh.tets[t], reference.mesh.tets[t]) << t;
    EXPECT_EQ(again.mesh.patches.size(), reference.mesh.patches.size());
  };
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE("call " + std::to_string(k + 2));
    expect_same(mesh::build_mesh(c));
  }
#if defined(__SSE__)
  const unsigned saved = _mm_getcsr();
  const unsigned changed = (saved | 0x8040u /* FTZ, DAZ */ | 0x6000u /* round toward zero */);
  _mm_setcsr(changed);
  const mesh::MeshFile again = mesh::build_mesh(c);
  const unsigned after = _mm_getcsr();
  _mm_setcsr(saved);
  EXPECT_EQ(after & ~0x3Fu, changed & ~0x3Fu);  // the caller's mode restored (sticky flags aside)
  SCOPED_TRACE("changed floating-point mode");
  expect_same(again);
#endif
}

TEST(MeshStage, LightsGradeTheWallsAndEnterTheStageKey) {
  Case c = load_case(kCorridor);
  const mesh::MeshFile plain = mesh::build_mesh(c);
  // An isotropic lamp 0.1 m under the ceiling, away from the luminaire box.
  const std::vector<mesh::GradingLight> lamp{{"lamp", {1.0, 0.6, 2.3}, nullptr}};
  const mesh::MeshFile graded = mesh::build_mesh(c, nullptr, lamp);
  mesh::validate_topology(graded.mesh);
  EXPECT_GT(graded.mesh.patches.size(), plain.mesh.patches.size() + 50);
  EXPECT_NEAR(graded.stats.tet_volume_sum, kCorridorVolume, 1e-9 * kCorridorVolume);
  EXPECT_EQ(plain.provenance.count("light_grading"), 0u);
  ASSERT_EQ(graded.provenance.count("light_grading"), 1u);
  EXPECT_NE(graded.provenance.at("light_grading").find("bisections"), std::string::npos);
  // The lights shape a graded mesh, so they are part of its key; with grading off they are not.
  auto has_light_key = [](const StageKey& k) {
    for (const auto& [name, value] : k)
      if (name.rfind("light", 0) == 0) return true;
    return false;
  };
  EXPECT_TRUE(has_light_key(mesh::mesh_key(c)));
  const Case moved = load_case(kCorridor, {"light.downlight_1.position=[2.5, 0.6, 2.295]"});
  EXPECT_NE(to_text(mesh::mesh_key(moved)), to_text(mesh::mesh_key(c)));
  EXPECT_FALSE(has_light_key(mesh::mesh_key(load_case(kCorridor, {"mesh.light_grading=0"}))));
  c.mesh.light_grading = 0;
  const mesh::MeshFile off = mesh::build_mesh(c, nullptr, lamp);
  EXPECT_EQ(off.mesh.patches.size(), plain.mesh.patches.size());
  EXPECT_NE(off.provenance.at("left_out").find("light_grading = 0"), std::string::npos);
}
