// [solver] method = "auto" (solver/stage/auto_method.h): the zone method for a small isotropic
// scene, DOM where the zone method would leave anisotropic scattering out or where its dense
// exchange areas would not fit, and a named method left as it is.
#include "solver/stage/auto_method.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/case.h"
#include "solver/stage/solve_stage.h"
#include "tests/solver/direct/scenes.h"

using namespace vst;

namespace {

Case box_case(const std::vector<std::string>& overrides = {}) {
  const std::string text = R"(schema = 1
[[enclosure]]
min = [0.0, 0.0, 0.0]
max = [2.0, 2.0, 2.0]
material = "wall"
[[material]]
name = "wall"
reflectance = 0.6
[[light]]
type = "point"
position = [1.0, 1.0, 1.7]
intensity = 200.0
[medium]
type = "homogeneous"
value = 2e-5
albedo = 0.5
)";
  return parse_case(text, "box.toml", overrides);
}

mesh::MeshFile box_file(int cells) {
  mesh::MeshFile f;
  f.mesh = direct::testing::box_mesh(glm::ivec3(cells), glm::dvec3(0), glm::dvec3(2));
  for (auto& p : f.mesh.patches) p.material = 0;
  f.material_names = {"wall"};
  f.medium_times = {0.0};  // the mesh stage's frame of the homogeneous smoke
  f.medium_frames = {std::vector<double>(f.mesh.num_tets(), 2e-5)};
  return f;
}

bool both_built() { return solver::method_available(SolverMethod::Zone) && solver::method_available(SolverMethod::Dom); }

}  // namespace

TEST(AutoMethod, IsTheDefaultAndPicksZoneForASmallIsotropicScene) {
  if (!both_built()) GTEST_SKIP() << "needs both the zone method and DOM";
  const Case c = box_case();
  ASSERT_EQ(c.solver.method, SolverMethod::Auto);
  const solver::MethodChoice m = solver::choose_method(c, box_file(3));
  EXPECT_EQ(m.method, SolverMethod::Zone);
  EXPECT_NE(m.reason.find("method auto -> zone"), std::string::npos) << m.reason;
  EXPECT_EQ(solver::with_method(c, m).solver.method, SolverMethod::Zone);
}

TEST(AutoMethod, PicksDomForAnisotropicScattering) {
  if (!both_built()) GTEST_SKIP() << "needs both the zone method and DOM";
  const solver::MethodChoice m = solver::choose_method(box_case({"medium.asymmetry=0.6"}), box_file(3));
  EXPECT_EQ(m.method, SolverMethod::Dom);
  EXPECT_NE(m.reason.find("anisotropic scattering (g = 0.6"), std::string::npos) << m.reason;
}

TEST(AutoMethod, PicksDomWhereTheExchangeAreasWouldNotFit) {
  if (!both_built()) GTEST_SKIP() << "needs both the zone method and DOM";
  // 24^3 x 6 = 82,944 tets, one gas zone each at 1 cm: ~1e5 zones, about 4e11 bytes.
  const solver::MethodChoice m = solver::choose_method(box_case({"solver.zone_size=0.01"}), box_file(24));
  EXPECT_EQ(m.method, SolverMethod::Dom);
  EXPECT_NE(m.reason.find("GB of dense exchange areas"), std::string::npos) << m.reason;
  // The same mesh with the default 0.5 m zones fits.
  EXPECT_EQ(solver::choose_method(box_case(), box_file(24)).method, SolverMethod::Zone);
}

TEST(AutoMethod, ANamedMethodIsKept) {
  const solver::MethodChoice m = solver::choose_method(box_case({"solver.method=zone", "medium.asymmetry=0.6"}), box_file(3));
  EXPECT_EQ(m.method, SolverMethod::Zone);
  EXPECT_TRUE(m.reason.empty());
}
