// Angular sets: weights positive and summing to 4 pi, odd moments zero, second moments 4 pi/3
// delta_ij (exact for S_N and T_N by symmetry), the half-range first moment pi (exact for
// S4..S8; within 1.5 % for S10..S16 and sets of >= 100 directions), counts, and strict spelling.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "solver/dom/angular_set.h"

namespace vst::dom {
namespace {

constexpr double kPi = std::numbers::pi;

struct Moments {
  double w_sum = 0, min_w = 1e300, half = 0;
  glm::dvec3 first{0};
  double second[3][3] = {};
};

Moments moments(const AngularSet& s) {
  Moments m;
  for (std::size_t i = 0; i < s.size(); ++i) {
    m.w_sum += s.w[i];
    m.min_w = std::min(m.min_w, s.w[i]);
    m.first += s.w[i] * s.dir[i];
    if (s.dir[i].x > 0) m.half += s.w[i] * s.dir[i].x;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) m.second[a][b] += s.w[i] * s.dir[i][a] * s.dir[i][b];
    EXPECT_NEAR(s.dir[i].x * s.dir[i].x + s.dir[i].y * s.dir[i].y + s.dir[i].z * s.dir[i].z, 1.0, 1e-14);
  }
  return m;
}

TEST(AngularSet, EveryFamilyIntegratesLowMomentsExactly) {
  const char* all[] = {"S2", "S4", "S6", "S8", "S10",    "S12",     "S14",    "S16",   "T1",
                       "T2", "T3", "T4", "T8", "FVM4x8", "FVM8x16", "FDS100", "FDS300"};
  for (const char* sp : all) {
    SCOPED_TRACE(sp);
    const AngularSet s = make_angular_set(sp);
    const Moments m = moments(s);
    EXPECT_NEAR(m.w_sum, 4 * kPi, 1e-12);
    EXPECT_GT(m.min_w, 0);
    EXPECT_NEAR(m.first.x, 0, 1e-12);
    EXPECT_NEAR(m.first.y, 0, 1e-12);
    EXPECT_NEAR(m.first.z, 0, 1e-12);
    const bool exact_second = sp[0] == 'S' || sp[0] == 'T';  // octahedral symmetry
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        EXPECT_NEAR(m.second[a][b], a == b ? 4 * kPi / 3 : 0.0,
                    a != b || exact_second ? 1e-12 : (s.size() < 100 ? 0.05 : 0.01) * 4 * kPi / 3);
    const std::string name = sp;
    const bool exact_half = name == "S4" || name == "S6" || name == "S8";
    // Finite-volume and T_N sets use point directions: their half-range moment converges with
    // the number of directions (the solver renormalises wall fluxes per face, sweep.h).
    const double tol = exact_half ? 1e-12 : name[0] == 'S' && name != "S2" ? 0.015 : s.size() >= 100 ? 0.012 : 0.16;
    EXPECT_NEAR(m.half, kPi, tol * kPi);
    std::printf("%-8s %4zu directions, half-range moment / pi - 1 = %+.2e\n", sp, s.size(), m.half / kPi - 1);
  }
}

TEST(AngularSet, Counts) {
  for (int N = 2; N <= 16; N += 2) EXPECT_EQ(level_symmetric(N).size(), std::size_t(N * (N + 2)));
  for (int N = 1; N <= 6; ++N) EXPECT_EQ(thurgood(N).size(), std::size_t(8 * N * N));
  EXPECT_EQ(polar_azimuthal(6, 12).size(), 72u);
  EXPECT_EQ(fds_angles(100).size(), 104u);  // FDS's default NUMBER_RADIATION_ANGLES = 100 gives 104
}

TEST(AngularSet, S4IsTheTabulatedSet) {
  // Modest, Radiative Heat Transfer, Table 16.1: S4 mu = 0.2958759, 0.9082483, w = pi/6.
  const AngularSet s = level_symmetric(4);
  double lo = 1, hi = 0;
  for (const auto& d : s.dir) lo = std::min(lo, std::abs(d.x)), hi = std::max(hi, std::abs(d.x));
  EXPECT_NEAR(lo, 0.2958759, 1e-7);
  EXPECT_NEAR(hi, 0.9082483, 1e-7);
  for (double w : s.w) EXPECT_NEAR(w, kPi / 6, 1e-12);
}

TEST(AngularSet, StrictSpelling) {
  for (const char* bad : {"", "S3", "S18", "s8", "T0", "T21", "FVM3x8", "FVM4x6", "FVM4", "FDS", "FDS5", "X8", "S8 "}) {
    EXPECT_FALSE(valid_angular_spelling(bad)) << bad;
    try {
      make_angular_set(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const Error& e) { EXPECT_EQ(e.category(), ErrorCategory::CaseFile); }
  }
}

}  // namespace
}  // namespace vst::dom
