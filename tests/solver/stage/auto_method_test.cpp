// [solver] method = "auto" (solver/stage/auto_method.h): the zone method for a small isotropic
// scene, DOM where the zone method would leave anisotropic scattering out or where its dense
// exchange areas would not fit, and a named method left as it is.
#include "solver/stage/auto_method.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/case.h"
#include "solver/stage/solve_stage.h"
#include "tests/solver/stage/box_scene.h"

using namespace vst;

namespace {

using solver::box_case;
using solver::box_file;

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
  // 24^3 x 6 = 82,944 tets, one gas zone each at 1 cm: ~8e4 zones, about 4e11 bytes.
  const solver::MethodChoice m = solver::choose_method(box_case({"solver.zone_size=0.01"}), box_file(24));
  EXPECT_EQ(m.method, SolverMethod::Dom);
  EXPECT_NE(m.reason.find("GB of dense exchange areas"), std::string::npos) << m.reason;
  // The same mesh with the case's 1 m zones fits.
  EXPECT_EQ(solver::choose_method(box_case(), box_file(24)).method, SolverMethod::Zone);
}

TEST(AutoMethod, ANamedMethodIsKept) {
  const solver::MethodChoice m = solver::choose_method(box_case({"solver.method=zone", "medium.asymmetry=0.6"}), box_file(3));
  EXPECT_EQ(m.method, SolverMethod::Zone);
  EXPECT_TRUE(m.reason.empty());
}
