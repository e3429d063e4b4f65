// The solver stage's one convergence rule (solve_stage.h): residual within tolerance per band,
// then the collided energy balance within what the solver holds it to.
#include "solver/stage/solve_stage.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vst::solver {
namespace {

transport::TransportResult converged_rgb() {
  transport::TransportResult r;
  r.converged = true;
  r.tolerance = 1e-6;
  r.balance_limit = 1e-5;
  r.bands.assign(3, {12, 5e-7, true});
  r.balance.rel_errors = {1e-8, 2e-8, 3e-8};
  return r;
}

TEST(Convergence, ConvergedBandsHaveNoShortfall) {
  EXPECT_TRUE(convergence_shortfalls(converged_rgb(), optics::BandSet::rgb()).empty());
}

TEST(Convergence, ABandShortOfItsResidualIsNamedWithTheFigures) {
  transport::TransportResult r = converged_rgb();
  r.converged = false;
  r.bands[1] = {500, 3.1e-4, false};
  r.balance.rel_errors[1] = 0.2;  // follows from the residual: not said twice
  const auto s = convergence_shortfalls(r, optics::BandSet::rgb());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0], "band G: residual 3.10e-04 after 500 iterations, tolerance 1.0e-06");
}

TEST(Convergence, ABalanceBeyondTheSolversLimitIsAShortfall) {
  transport::TransportResult r = converged_rgb();
  r.balance.rel_errors[2] = 2e-5;
  const auto s = convergence_shortfalls(r, optics::BandSet::rgb());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0], "band B: collided energy balance off by 2.00e-05, limit 1.0e-05");
  r.balance.rel_errors[2] = std::nan("");
  EXPECT_EQ(convergence_shortfalls(r, optics::BandSet::rgb()).size(), 1u);
}

TEST(Convergence, RoundOffAndNoClaimAreNotShortfalls) {
  transport::TransportResult r = converged_rgb();
  r.tolerance = 1e-14;
  r.balance_limit = 1e-13;
  r.balance.rel_errors = {5e-13, 1e-14, 0};  // below the 1e-12 round-off floor
  EXPECT_TRUE(convergence_shortfalls(r, optics::BandSet::rgb()).empty());
  r.balance_limit = 0;  // e.g. zone exchange areas without smoothing: no balance promised
  r.balance.rel_errors = {0.1, 0.1, 0.1};
  EXPECT_TRUE(convergence_shortfalls(r, optics::BandSet::rgb()).empty());
}

TEST(Convergence, ASolverWithoutPerBandFiguresIsJudgedAsAWhole) {
  transport::TransportResult r;
  r.converged = false;
  r.tolerance = 1e-6;
  r.residual = 0.5;
  r.iterations = 7;
  const auto s = convergence_shortfalls(r, optics::BandSet::grey());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0], "residual 5.00e-01 after 7 iterations, tolerance 1.0e-06");
}

}  // namespace
}  // namespace vst::solver
