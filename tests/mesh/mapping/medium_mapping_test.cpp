// Exact tet/box overlap volumes and the conservative grid-to-tet mapping: analytic volumes,
// partitions of unity, conservation of ∫f dV on uniform and stretched grids, what is left out
// (outside the grid, solid cells), thread-count independence, and the range query.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <cmath>
#include <numeric>
#include <random>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/field/medium_mapping.h"

using namespace vst::mesh;
using glm::dvec3;

namespace {

double tet_volume(const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& d) {
  return std::abs(glm::dot(b - a, glm::cross(c - a, d - a))) / 6;
}

std::array<dvec3, 4> random_tet(std::mt19937_64& rng, double lo = 0, double hi = 1) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::array<dvec3, 4> t;
  do {
    for (auto& p : t) p = {u(rng), u(rng), u(rng)};
  } while (tet_volume(t[0], t[1], t[2], t[3]) < 1e-3 * std::pow(hi - lo, 3));
  return t;
}

double overlap(const std::array<dvec3, 4>& t, const dvec3& lo, const dvec3& hi) {
  return tet_box_overlap_volume(t[0], t[1], t[2], t[3], lo, hi);
}

// Nodes 0..n on [a, b] with geometric stretching ratio r between neighbouring cells.
std::vector<double> stretched_axis(double a, double b, int n, double r) {
  std::vector<double> x(std::size_t(n) + 1);
  double total = 0, h = 1;
  for (int i = 0; i < n; ++i, h *= r) total += h;
  x[0] = a;
  h = (b - a) / total;
  for (int i = 1; i <= n; ++i, h *= r) x[std::size_t(i)] = x[std::size_t(i) - 1] + h;
  x.back() = b;
  return x;
}

// The Kuhn (Freudenthal) split of a grid of boxes into 6 tets each: for every permutation of
// the axes, the path from the low corner through the box edges to the high corner. Conforming
// across boxes; interior nodes optionally jittered (by < 15 % of a box, keeping every tet
// positively oriented) so that tet faces do not line up with grid planes.
TetMesh kuhn_mesh(const dvec3& lo, const dvec3& hi, std::array<int, 3> n, double jitter, unsigned seed) {
  TetMesh m;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const dvec3 h = (hi - lo) / dvec3(n[0], n[1], n[2]);
  auto id = [&](int i, int j, int k) { return std::int32_t(i + (n[0] + 1) * (j + (n[1] + 1) * k)); };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        dvec3 p = lo + dvec3(i, j, k) * h;
        const bool interior = i > 0 && j > 0 && k > 0 && i < n[0] && j < n[1] && k < n[2];
        if (interior) p += dvec3(u(rng), u(rng), u(rng)) * h;
        m.points.push_back(p);
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& p : perms) {
          std::array<int, 3> c = {i, j, k};
          std::array<std::int32_t, 4> t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[std::size_t(p[s])];
            t[std::size_t(s) + 1] = id(c[0], c[1], c[2]);
          }
          const auto& P = m.points;
          if (glm::dot(P[t[1]] - P[t[0]], glm::cross(P[t[2]] - P[t[0]], P[t[3]] - P[t[0]])) < 0) std::swap(t[2], t[3]);
          m.tets.push_back(t);
        }
  return m;
}

GridField make_grid(std::vector<double> x, std::vector<double> y, std::vector<double> z) {
  GridField g;
  g.x = std::move(x);
  g.y = std::move(y);
  g.z = std::move(z);
  g.source = "test grid";
  return g;
}

dvec3 cell_centre(const GridField& g, int i, int j, int k) {
  return {(g.x[i] + g.x[i + 1]) / 2, (g.y[j] + g.y[j + 1]) / 2, (g.z[k] + g.z[k + 1]) / 2};
}

template <class F>
std::vector<double> sample_cells(const GridField& g, F f) {
  std::vector<double> v(g.num_cells());
  for (int k = 0; k < g.nz(); ++k)
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i) v[g.index(i, j, k)] = f(cell_centre(g, i, j, k));
  return v;
}

double cell_volume(const GridField& g, std::size_t c) {
  const int i = int(c % g.nx()), j = int((c / g.nx()) % g.ny()), k = int(c / (std::size_t(g.nx()) * g.ny()));
  return (g.x[i + 1] - g.x[i]) * (g.y[j + 1] - g.y[j]) * (g.z[k + 1] - g.z[k]);
}

double grid_integral(const GridField& g, const std::vector<double>& f) {
  double s = 0;
  for (std::size_t c = 0; c < f.size(); ++c)
    if (g.solid.empty() || !g.solid[c]) s += f[c] * cell_volume(g, c);
  return s;
}

double mesh_integral(const TetMesh& m, const std::vector<double>& avg) {
  double s = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& q = m.tets[t];
    s += avg[t] * tet_volume(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]);
  }
  return s;
}

const auto smooth = [](const dvec3& p) { return 1.0 + 0.5 * std::sin(4 * p.x) * std::cos(3 * p.y) + p.z * p.z; };
const auto step = [](const dvec3& p) { return p.x + 0.7 * p.y - 0.4 * p.z > 0.55 ? 3.0 : 0.01; };

}  // namespace

// ---------------------------------------------------------------------------------------------
// tet_box_overlap_volume

TEST(TetBoxOverlap, BoxContainingTetGivesTetVolume) {
  std::mt19937_64 rng(1);
  for (int n = 0; n < 200; ++n) {
    const auto t = random_tet(rng);
    const double v = tet_volume(t[0], t[1], t[2], t[3]);
    EXPECT_NEAR(overlap(t, dvec3(-1), dvec3(2)), v, 1e-15 * v);
    // A box just larger than the bounding box on one side only still contains the tet, but
    // goes through the clipping path with planes that do not cut.
    dvec3 lo = glm::min(glm::min(t[0], t[1]), glm::min(t[2], t[3])),
          hi = glm::max(glm::max(t[0], t[1]), glm::max(t[2], t[3]));
    EXPECT_NEAR(overlap(t, lo, hi), v, 1e-15 * v);
  }
}

TEST(TetBoxOverlap, DisjointTouchingAndEmptyBoxesGiveZero) {
  const std::array<dvec3, 4> t = {dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1)};
  EXPECT_EQ(overlap(t, dvec3(2), dvec3(3)), 0.0);
  EXPECT_EQ(overlap(t, dvec3(-1, -1, -1), dvec3(0, 1, 1)), 0.0);           // shares the face x = 0 only
  EXPECT_EQ(overlap(t, dvec3(0.6, 0.6, 0), dvec3(1, 1, 1)), 0.0);          // beyond the slanted face
  EXPECT_EQ(overlap(t, dvec3(0.1, 0.1, 0.1), dvec3(0.1, 0.5, 0.5)), 0.0);  // flat box
  const std::array<dvec3, 4> flat = {dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(1, 1, 0)};
  EXPECT_EQ(overlap(flat, dvec3(-1), dvec3(2)), 0.0);
}

TEST(TetBoxOverlap, AnalyticVolumesOfTheCornerTet) {
  // T = {x, y, z >= 0, x + y + z <= 1}, |T| = 1/6.
  const std::array<dvec3, 4> t = {dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1)};
  // Half-cube [0, 1/2]^3: the cube (1/8) minus its corner beyond x+y+z = 1, which is the
  // simplex u+v+w < 1/2 in u = 1/2 - x etc., of volume (1/2)^3/6 = 1/48: 1/8 - 1/48 = 5/48.
  EXPECT_NEAR(overlap(t, dvec3(0), dvec3(0.5)), 5.0 / 48, 1e-16);
  // x >= 1/2 leaves the simplex of edge 1/2: 1/48.
  EXPECT_NEAR(overlap(t, dvec3(0.5, 0, 0), dvec3(1)), 1.0 / 48, 1e-16);
  // x, y <= 1/2: ∫∫_{[0,1/2]^2} (1 - x - y) dx dy = 1/4 - 1/8 = 1/8.
  EXPECT_NEAR(overlap(t, dvec3(0), dvec3(0.5, 0.5, 1)), 1.0 / 8, 1e-16);
  // z in [1/4, 1/2]: the simplex scaled by (3/4)^3 minus (1/2)^3: (27/64 - 8/64)/6 = 19/384.
  EXPECT_NEAR(overlap(t, dvec3(-1, -1, 0.25), dvec3(2, 2, 0.5)), 19.0 / 384, 1e-16);
  // A Kuhn tet (x >= y >= z in the unit cube) with vertices on the box planes: ∩ [0,1/2]^3 is
  // the same tet scaled by 1/2: (1/2)^3 / 6 = 1/48.
  const std::array<dvec3, 4> k = {dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(1, 1, 0), dvec3(1, 1, 1)};
  EXPECT_NEAR(overlap(k, dvec3(0), dvec3(0.5)), 1.0 / 48, 1e-16);
  EXPECT_NEAR(overlap(k, dvec3(0), dvec3(1)), 1.0 / 6, 1e-16);
}

TEST(TetBoxOverlap, TwoSidesOfAPlaneSumToTheTetVolume) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 300; ++n) {
    const auto t = random_tet(rng);
    const double v = tet_volume(t[0], t[1], t[2], t[3]);
    const int axis = n % 3;
    dvec3 below_hi(2), above_lo(-1);
    below_hi[axis] = above_lo[axis] = u(rng);
    const double below = overlap(t, dvec3(-1), below_hi), above = overlap(t, above_lo, dvec3(2));
    EXPECT_GE(below, 0);
    EXPECT_GE(above, 0);
    EXPECT_NEAR(below + above, v, 1e-14 * v) << "tet " << n;
  }
}

TEST(TetBoxOverlap, BoxesTilingTheBoundingBoxSumToTheTetVolume) {
  std::mt19937_64 rng(3);
  double worst = 0;
  for (int n = 0; n < 100; ++n) {
    const auto t = random_tet(rng);
    const double v = tet_volume(t[0], t[1], t[2], t[3]);
    const dvec3 lo = glm::min(glm::min(t[0], t[1]), glm::min(t[2], t[3])),
                hi = glm::max(glm::max(t[0], t[1]), glm::max(t[2], t[3]));
    const auto xs = stretched_axis(lo.x, hi.x, 5, 1.4), ys = stretched_axis(lo.y, hi.y, 4, 0.7),
               zs = stretched_axis(lo.z, hi.z, 6, 1.1);
    double sum = 0;
    for (std::size_t k = 0; k + 1 < zs.size(); ++k)
      for (std::size_t j = 0; j + 1 < ys.size(); ++j)
        for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
          const double o = overlap(t, {xs[i], ys[j], zs[k]}, {xs[i + 1], ys[j + 1], zs[k + 1]});
          ASSERT_GE(o, 0);
          ASSERT_LE(o, (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]) * (zs[k + 1] - zs[k]) * (1 + 1e-12));
          sum += o;
        }
    worst = std::max(worst, std::abs(sum - v) / v);
  }
  RecordProperty("max_rel_roundoff", std::to_string(worst));
  std::printf("tiling round-off: max |sum of 120 overlaps - |T|| / |T| = %.3g\n", worst);
  EXPECT_LT(worst, 1e-13);
}

TEST(TetBoxOverlap, IndependentOfVertexOrderAndOrientation) {
  std::mt19937_64 rng(4);
  const auto t = random_tet(rng);
  const double ref = overlap(t, dvec3(0.2, 0.3, 0.1), dvec3(0.7, 0.8, 0.6));
  ASSERT_GT(ref, 0);
  std::array<int, 4> perm = {0, 1, 2, 3};
  do {
    const std::array<dvec3, 4> p = {t[perm[0]], t[perm[1]], t[perm[2]], t[perm[3]]};
    EXPECT_NEAR(overlap(p, dvec3(0.2, 0.3, 0.1), dvec3(0.7, 0.8, 0.6)), ref, 1e-15);
  } while (std::next_permutation(perm.begin(), perm.end()));
}

TEST(TetBoxOverlap, FarFromTheOriginStaysAccurate) {
  // Building coordinates of hundreds of metres with 0.1 m tets: round-off grows with
  // |x| / size, here 1e4, so 1e-11 relative is what double precision allows.
  std::mt19937_64 rng(5);
  const dvec3 offset(812.5, -330.25, 97.0);
  for (int n = 0; n < 50; ++n) {
    auto t = random_tet(rng);
    const double ref = overlap(t, dvec3(0.25), dvec3(0.75));
    for (auto& p : t) p = p * 0.1 + offset;
    EXPECT_NEAR(overlap(t, dvec3(0.025) + offset, dvec3(0.075) + offset) / 1e-3, ref, 1e-11);
  }
}

// ---------------------------------------------------------------------------------------------
// map_field_to_tets

TEST(MediumMapping, KuhnCubeConservesTheIntegralOnAStretchedGrid) {
  const TetMesh m = kuhn_mesh(dvec3(0), dvec3(1), {1, 1, 1}, 0, 0);
  GridField g = make_grid(stretched_axis(0, 1, 7, 1.3), stretched_axis(0, 1, 5, 0.8), stretched_axis(0, 1, 6, 1.0));
  g.times = {0, 10};
  g.frames = {sample_cells(g, smooth), sample_cells(g, step)};
  MappingReport report;
  const auto avg = map_field_to_tets(m, g, &report);
  ASSERT_EQ(avg.size(), 2u);
  for (int f = 0; f < 2; ++f) {
    const double exact = grid_integral(g, g.frames[f]);
    EXPECT_NEAR(mesh_integral(m, avg[f]), exact, 1e-12 * exact) << "frame " << f;
  }
  EXPECT_LT(report.integral_rel_error, 1e-12);
  EXPECT_LT(report.clip_volume_rel_error, 1e-12);
  EXPECT_EQ(report.tets_partly_outside, 0u);
  EXPECT_EQ(report.max_uncovered_fraction, 0.0);
  EXPECT_EQ(report.tets_touching_solid, 0u);
}

TEST(MediumMapping, JitteredMeshConservesSmoothAndDiscontinuousFields) {
  const TetMesh m = kuhn_mesh(dvec3(-0.5, 0, 1), dvec3(1.5, 1.2, 2.4), {7, 5, 6}, 0.15, 11);
  GridField g =
      make_grid(stretched_axis(-0.5, 1.5, 13, 1.15), stretched_axis(0, 1.2, 11, 0.9), stretched_axis(1, 2.4, 9, 1.2));
  g.times = {0, 1, 2};
  g.frames = {sample_cells(g, smooth), sample_cells(g, step), std::vector<double>(g.num_cells(), 0.25)};
  MappingReport report;
  const auto avg = map_field_to_tets(m, g, &report);
  for (int f = 0; f < 2; ++f) {
    const double exact = grid_integral(g, g.frames[f]);
    EXPECT_NEAR(mesh_integral(m, avg[f]), exact, 1e-12 * exact) << "frame " << f;
  }
  // A constant field maps to the same constant in every tet (the overlaps tile each tet).
  for (double v : avg[2]) ASSERT_NEAR(v, 0.25, 1e-13);
  // Averages stay within the range of the field.
  for (double v : avg[1]) {
    ASSERT_GE(v, 0.01 * (1 - 1e-12));
    ASSERT_LE(v, 3.0 * (1 + 1e-12));
  }
  EXPECT_LT(report.integral_rel_error, 1e-12);
  EXPECT_LT(report.clip_volume_rel_error, 1e-12);
  std::printf("jittered mesh: integral_rel_error %.3g, clip_volume_rel_error %.3g\n", report.integral_rel_error,
              report.clip_volume_rel_error);
}

TEST(MediumMapping, AgreesWithPerCellOverlaps) {
  // The slab sweep and the independent six-plane clip of tet_box_overlap_volume must agree.
  const TetMesh m = kuhn_mesh(dvec3(0), dvec3(1), {2, 2, 2}, 0.12, 5);
  GridField g = make_grid(stretched_axis(0, 1, 4, 1.5), stretched_axis(0, 1, 3, 1.0), stretched_axis(0, 1, 5, 0.7));
  g.times = {0};
  g.frames = {sample_cells(g, smooth)};
  const auto avg = map_field_to_tets(m, g);
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& q = m.tets[t];
    const std::array<dvec3, 4> tet = {m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]};
    double integral = 0;
    for (int k = 0; k < g.nz(); ++k)
      for (int j = 0; j < g.ny(); ++j)
        for (int i = 0; i < g.nx(); ++i)
          integral +=
              g.frames[0][g.index(i, j, k)] * overlap(tet, {g.x[i], g.y[j], g.z[k]}, {g.x[i + 1], g.y[j + 1], g.z[k + 1]});
    const double v = tet_volume(tet[0], tet[1], tet[2], tet[3]);
    EXPECT_NEAR(avg[0][t], integral / v, 1e-13 * avg[0][t]) << "tet " << t;
  }
}

TEST(MediumMapping, PartsOutsideTheGridCountAsZeroAndAreReported) {
  // Grid covers x in [0, 1/2] of the unit cube. The Kuhn tet with x the smallest coordinate
  // (z >= y >= x) has 1/8 of its volume at x > 1/2; the one with x largest has 7/8 there.
  const TetMesh m = kuhn_mesh(dvec3(0), dvec3(1), {1, 1, 1}, 0, 0);
  GridField g = make_grid({0, 0.25, 0.5}, {0, 1}, {0, 0.5, 1});
  g.times = {0};
  g.frames = {std::vector<double>(g.num_cells(), 2.0)};
  MappingReport report;
  const auto avg = map_field_to_tets(m, g, &report);
  EXPECT_NEAR(mesh_integral(m, avg[0]), 2.0 * 0.5, 1e-14);
  EXPECT_EQ(report.tets_partly_outside, 6u);
  EXPECT_NEAR(report.max_uncovered_fraction, 7.0 / 8, 1e-14);
  double lo = 1e9, hi = 0;
  for (double v : avg[0]) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_NEAR(lo, 2.0 / 8, 1e-14);
  EXPECT_NEAR(hi, 2.0 * 7 / 8, 1e-14);
  EXPECT_LT(report.integral_rel_error, 1e-13);
  EXPECT_LT(report.clip_volume_rel_error, 1e-13);
}

TEST(MediumMapping, SolidCellsCountAsZeroAndAreReported) {
  const TetMesh m = kuhn_mesh(dvec3(0), dvec3(1), {1, 1, 1}, 0, 0);
  GridField g = make_grid({0, 0.5, 1}, {0, 1}, {0, 1});
  g.times = {0};
  g.frames = {{5.0, 1.0}};
  g.solid = {1, 0};  // x < 1/2 is an obstruction
  MappingReport report;
  const auto avg = map_field_to_tets(m, g, &report);
  EXPECT_NEAR(mesh_integral(m, avg[0]), 1.0 * 0.5, 1e-14);
  EXPECT_EQ(report.tets_touching_solid, 6u);  // every Kuhn tet contains the origin's corner
  EXPECT_NEAR(report.max_solid_fraction, 7.0 / 8, 1e-14);
  EXPECT_EQ(report.tets_partly_outside, 0u);
}

TEST(MediumMapping, OrientationOfInputTetsDoesNotMatter) {
  TetMesh m = kuhn_mesh(dvec3(0), dvec3(1), {2, 1, 1}, 0.1, 8);
  GridField g = make_grid(stretched_axis(0, 1, 5, 1.2), {0, 0.5, 1}, {0, 0.3, 1});
  g.times = {0};
  g.frames = {sample_cells(g, step)};
  const auto a = map_field_to_tets(m, g);
  for (auto& t : m.tets) std::swap(t[0], t[1]);  // every tet now negatively oriented
  const auto b = map_field_to_tets(m, g);
  for (std::size_t t = 0; t < a[0].size(); ++t) EXPECT_NEAR(a[0][t], b[0][t], 1e-14);
}

TEST(MediumMapping, ResultsDoNotDependOnThreadCount) {
  const TetMesh m = kuhn_mesh(dvec3(0), dvec3(1), {6, 5, 4}, 0.1, 3);
  GridField g = make_grid(stretched_axis(0, 1, 9, 1.1), stretched_axis(0, 1, 7, 1.0), stretched_axis(0, 1, 8, 0.9));
  g.times = {0};
  g.frames = {sample_cells(g, smooth)};
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  MappingReport r1, r3;
  const auto one = map_field_to_tets(m, g, &r1);
  omp_set_num_threads(3);
  const auto three = map_field_to_tets(m, g, &r3);
  omp_set_num_threads(saved);
  EXPECT_EQ(one, three);  // bit for bit
  EXPECT_EQ(r1.integral_rel_error, r3.integral_rel_error);
}

TEST(MediumMapping, RejectsAnInvalidField) {
  const TetMesh m = kuhn_mesh(dvec3(0), dvec3(1), {1, 1, 1}, 0, 0);
  GridField g = make_grid({0, 1}, {0, 1}, {0, 1});
  g.times = {0};
  g.frames = {{-1.0}};
  EXPECT_THROW(map_field_to_tets(m, g), vst::Error);
}

TEST(MediumMapping, CorridorSizedMeshIsFastAndConservative) {
  // The reference corridor's CFD grid (50 × 12 × 24 cells of 0.1 m over 5 × 1.2 × 2.4 m) and
  // about 1e5 jittered tets whose size does not match the cells.
  const TetMesh m = kuhn_mesh(dvec3(0), dvec3(5, 1.2, 2.4), {52, 13, 25}, 0.15, 21);
  GridField g = make_grid(stretched_axis(0, 5, 50, 1), stretched_axis(0, 1.2, 12, 1), stretched_axis(0, 2.4, 24, 1));
  const auto plume = [](const dvec3& p) {
    return 1e-4 * std::exp(-((p.x - 4) * (p.x - 4) + (p.y - 0.6) * (p.y - 0.6)) / 0.5) * (p.z > 1.6 ? 1.0 : 0.2);
  };
  g.times = {0, 30, 60};
  g.frames = {sample_cells(g, plume), sample_cells(g, smooth), sample_cells(g, step)};
  MappingReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();  // process CPU time, all threads: robust on a busy machine
  const auto avg = map_field_to_tets(m, g, &report);
  const double cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int f = 0; f < 3; ++f) {
    const double exact = grid_integral(g, g.frames[f]);
    EXPECT_NEAR(mesh_integral(m, avg[f]), exact, 1e-12 * exact) << "frame " << f;
  }
  EXPECT_LT(report.clip_volume_rel_error, 1e-12);
  std::printf(
      "%zu tets on a 50x12x24 grid, 3 frames: %.3f s wall with %d threads, %.3f s CPU; "
      "integral_rel_error %.3g, clip_volume_rel_error %.3g\n",
      m.tets.size(), seconds, omp_get_max_threads(), cpu_seconds, report.integral_rel_error, report.clip_volume_rel_error);
  RecordProperty("seconds", std::to_string(seconds));
}

// ---------------------------------------------------------------------------------------------
// FieldRangeQuery

TEST(FieldRangeQuery, MinAndMaxOverFramesOfTheOverlappedCells) {
  GridField g = make_grid({0, 1, 3, 6}, {0, 1}, {0, 0.5, 1});
  g.times = {0, 1};
  //           k = 0: i = 0,1,2     k = 1: i = 0,1,2
  g.frames = {{1.0, 2.0, 3.0, 4.0, 5.0, 6.0}, {0.5, 7.0, 3.0, 4.0, 5.0, 9.0}};
  const FieldRangeQuery q(g);
  EXPECT_EQ(q.range(dvec3(0.1, 0.1, 0.1), dvec3(0.2, 0.2, 0.2)), (std::array<double, 2>{0.5, 1.0}));
  EXPECT_EQ(q.range(dvec3(0.5, 0.1, 0.1), dvec3(2.0, 0.2, 0.2)), (std::array<double, 2>{0.5, 7.0}));
  EXPECT_EQ(q.range(dvec3(-5), dvec3(50)), (std::array<double, 2>{0.5, 9.0}));
  // A box ending exactly on the face x = 1 does not reach into cell i = 1.
  EXPECT_EQ(q.range(dvec3(0.2, 0.1, 0.1), dvec3(1.0, 0.2, 0.2)), (std::array<double, 2>{0.5, 1.0}));
  // A point on that face is in the cell above it (upper-bound convention).
  EXPECT_EQ(q.range(dvec3(1.0, 0.5, 0.7), dvec3(1.0, 0.5, 0.7)), (std::array<double, 2>{5.0, 5.0}));
  EXPECT_EQ(q.range(dvec3(7, 0, 0), dvec3(8, 1, 1)), (std::array<double, 2>{0.0, 0.0}));  // misses
  EXPECT_DOUBLE_EQ(q.smallest_cell_edge(), 0.5);
}

TEST(FieldRangeQuery, SolidCellsAreIgnored) {
  GridField g = make_grid({0, 1, 2}, {0, 1}, {0, 1});
  g.times = {0};
  g.frames = {{8.0, 2.0}};
  g.solid = {1, 0};
  const FieldRangeQuery q(g);
  EXPECT_EQ(q.range(dvec3(0), dvec3(2, 1, 1)), (std::array<double, 2>{2.0, 2.0}));
  EXPECT_EQ(q.range(dvec3(0.1), dvec3(0.5)), (std::array<double, 2>{0.0, 0.0}));  // only solid
}
