// Cases that cannot fit in memory are refused up front with the estimate and the key to
// change; cases that fit are not (the estimates are lower bounds).
#include "app/resource_check.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace vst::app {
namespace {

Case box_case(const std::string& extra) {
  return parse_case("schema = 1\n[[enclosure]]\nmin = [0, 0, 0]\nmax = [10, 10, 3]\n" + extra, "box.toml");
}

TEST(ResourceCheck, TetBoundIsALowerBoundOfTheCount) {
  const Case c = box_case("[mesh]\nmax_tet_volume = 0.01\n");
  EXPECT_NEAR(estimate_resources(c).tets, 300.0 / 0.01, 1e-6);
}

TEST(ResourceCheck, AnImpossibleMeshIsRefusedNamingTheKey) {
  const Case c = box_case("[mesh]\nmax_tet_volume = 1e-9\n");  // >= 3e11 tets
  try {
    check_resources(c, 24.0 * (1ull << 30));
    FAIL() << "refused nothing";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::Usage);
    EXPECT_NE(e.message().find("mesh.max_tet_volume"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("GiB"), std::string::npos) << e.message();
  }
}

TEST(ResourceCheck, AHugeImageAndAHugeAngularSetAreRefusedNamingTheirKeys) {
  const Case img =
      box_case("[[camera]]\nname = \"big\"\nposition = [1, 1, 1]\nlook_at = [5, 5, 1]\nresolution = [16384, 16384]\n");
  try {
    check_resources(img, 4.0 * (1ull << 30));  // 16384^2 x 7 x 8 B = 14 GiB
    FAIL();
  } catch (const Error& e) { EXPECT_NE(e.message().find("camera.resolution"), std::string::npos) << e.message(); }
  const Case dom = box_case("[mesh]\nmax_tet_volume = 1e-4\n[solver]\nmethod = \"dom\"\nquadrature = \"FVM64x256\"\n");
  try {
    check_resources(dom, 24.0 * (1ull << 30));
    FAIL();
  } catch (const Error& e) { EXPECT_NE(e.message().find("solver.quadrature"), std::string::npos) << e.message(); }
}

TEST(ResourceCheck, OrdinaryCasesPass) {
  EXPECT_NO_THROW(check_resources(box_case("[mesh]\nmax_tet_volume = 0.01\n"), 2.0 * (1ull << 30)));
  EXPECT_GT(available_memory(), 1e8);
}

}  // namespace
}  // namespace vst::app
