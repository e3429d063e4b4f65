// The stiff matrix runner (validation/stiff.h): its pass/fail criteria, one tiny case through
// all three methods, and that every row of the matrix loads (case file and overrides).
#include <cmath>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "mesh/stage/mesh_stage.h"
#include "validation/stiff.h"

namespace vst::validation::stiff {
namespace {
namespace fs = std::filesystem;
const fs::path kFolder = fs::path(VST_SOURCE_DIR) / "validation";

StiffResult good() {
  StiffResult r;
  r.ran = r.converged = r.finite = r.non_negative = true;
  r.balance = 1e-9;
  return r;
}

TEST(Stiff, Criteria) {
  StiffResult r = good();
  EXPECT_TRUE(judge(r));
  r = good(), r.balance = 2 * kBalanceTolerance;
  EXPECT_FALSE(judge(r));
  r = good(), r.balance = NAN;
  EXPECT_FALSE(judge(r));
  r = good(), r.converged = false;
  EXPECT_FALSE(judge(r));
  r = good(), r.non_negative = false;
  EXPECT_FALSE(judge(r));
  r = good(), r.finite = false;
  EXPECT_FALSE(judge(r));
  r = good(), r.ran = false;
  EXPECT_FALSE(judge(r));
  // Monte Carlo: no convergence or balance, but a lost path fails it.
  r = good(), r.iterative = false, r.converged = false, r.balance = NAN;
  EXPECT_TRUE(judge(r));
  r.error = "paths lost or capped";
  EXPECT_FALSE(judge(r));
}

TEST(Stiff, OneTinyCaseThroughEveryMethod) {
  StiffCase c{"tiny",
              "test",
              "cases/stiff_box/case.toml",
              {"mesh.max_tet_volume=0.05", "mesh.patch_size=0.5", "medium.value=50", "medium.albedo=0.99",
               "medium.asymmetry=0.9", "solver.rays_per_zone=300", "solver.quadrature=S4"},
              true};
  RunOptions o;
  o.monte_carlo_paths = 300;
  CaseInfo info;
  const auto rs = run_case(c, kFolder, o, &info);
  ASSERT_EQ(rs.size(), 3u);
  std::set<std::string> methods;
  for (const auto& r : rs) {
    methods.insert(r.method);
    EXPECT_TRUE(r.pass) << r.method << ": " << r.error << " " << r.note;
    EXPECT_TRUE(r.finite && r.non_negative) << r.method;
    EXPECT_GT(r.iterations, 0) << r.method;
    if (r.iterative) {
      EXPECT_TRUE(r.converged) << r.method;
      EXPECT_LE(r.balance, kBalanceTolerance) << r.method;
    }
  }
  EXPECT_EQ(methods, (std::set<std::string>{"zone", "dom", "montecarlo"}));
  // K h of the mesh: between K x the shortest and K x the longest edge a tet of it may have.
  EXPECT_GT(info.tets, 10u);
  EXPECT_GT(info.tau_cell_mean, 50 * 0.02);
  EXPECT_LT(info.tau_cell_mean, 50 * 1.8);
  EXPECT_GE(info.tau_cell_max, info.tau_cell_mean);
  EXPECT_DOUBLE_EQ(info.albedo, 0.99);
}

TEST(Stiff, EveryRowOfTheMatrixLoads) {
  std::set<std::string> names;
  double k_lo = INFINITY, k_hi = 0;
  for (const auto& c : matrix()) {
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate " << c.name;
    const Case k = mesh::load_stage_case(kFolder / c.case_file, c.overrides);
    if (c.case_file == "cases/stiff_box/case.toml")
      k_lo = std::min(k_lo, k.medium.value), k_hi = std::max(k_hi, k.medium.value);
  }
  EXPECT_LE(k_lo, 1e-5);  // the K h range, 1e-6 .. 1e4, with h ~ 0.2 m
  EXPECT_GE(k_hi, 1e4);
}

}  // namespace
}  // namespace vst::validation::stiff
