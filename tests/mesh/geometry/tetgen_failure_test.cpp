// A TetGen failure never kills or hangs vst: call_isolated() turns a crash (abort, segfault)
// of the work it runs into vst::Error and stops it at a time limit, and tetrahedralise() runs
// TetGen that way. Regressions for the surfaces on which libtet 1.5.0 aborted or looped (a
// remeshed 96-gon prism enclosure, prisms cut by boxes, a 64-gon column): they now mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>
#include <thread>
#include <chrono>

#include "mesh/geometry/isolated_call.h"
#include "mesh/geometry/tetrahedralise.h"
#include "tests/mesh/geometry/geometry_test_cases.h"

namespace vst::mesh {
namespace {

namespace fs = std::filesystem;
using test::error_of;

TEST(IsolatedCall, ReturnsTheChildsBytes) {
  const std::vector<char> bytes = call_isolated(
      [] {
        return std::vector<char>{'o', 'k', '\0', 'x'};
      },
      ErrorCategory::Geometry, "test");
  EXPECT_EQ(bytes, (std::vector<char>{'o', 'k', '\0', 'x'}));
}

TEST(IsolatedCall, AnAbortBecomesAnError) {
  const auto [category, message] =
      error_of([] { call_isolated([]() -> std::vector<char> { std::abort(); }, ErrorCategory::Geometry, "the library"); });
  EXPECT_EQ(category, ErrorCategory::Geometry);
  EXPECT_NE(message.find("the library crashed"), std::string::npos) << message;
  EXPECT_NE(message.find("assertion"), std::string::npos) << message;
}

TEST(IsolatedCall, ASegfaultBecomesAnError) {
  const auto [category, message] = error_of([] {
    call_isolated(
        []() -> std::vector<char> {
          std::raise(SIGSEGV);
          return {};
        },
        ErrorCategory::Numerical, "the solver");
  });
  EXPECT_EQ(category, ErrorCategory::Numerical);
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer catches the SIGSEGV in the child, reports it and aborts (SIGABRT with
  // abort_on_error, else exit status 1): the signal differs, but the child's crash must still
  // reach the parent as this error, not kill it.
  EXPECT_NE(message.find("the solver"), std::string::npos) << message;
#else
  EXPECT_NE(message.find("the solver crashed (signal 11"), std::string::npos) << message;
#endif
}

TEST(IsolatedCall, AVstErrorKeepsCategoryAndLocation) {
  try {
    call_isolated(
        []() -> std::vector<char> {
          throw Error(ErrorCategory::CaseFile, "bad value", SourceLocation("case.toml", 7, 0, "mesh.x"));
        },
        ErrorCategory::Geometry, "test");
    ADD_FAILURE() << "expected a vst::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::CaseFile);
    EXPECT_EQ(e.message(), "bad value");
    EXPECT_EQ(e.where().file, "case.toml");
    EXPECT_EQ(e.where().line, 7);
    EXPECT_EQ(e.where().key, "mesh.x");
  }
}

TEST(IsolatedCall, AChildPastItsTimeLimitIsStoppedAndReported) {
  const auto start = std::chrono::steady_clock::now();
  const auto [category, message] = error_of([] {
    call_isolated(
        []() -> std::vector<char> {
          for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        },
        ErrorCategory::Geometry, "the looping library", 0.5);
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(category, ErrorCategory::Geometry);
  EXPECT_NE(message.find("the looping library did not finish within 0.5 s"), std::string::npos) << message;
  EXPECT_GE(seconds, 0.45);
  EXPECT_LT(seconds, 30.0);  // stopped, not waited for
}

TEST(IsolatedCall, AChildWithinItsTimeLimitReturnsItsBytes) {
  const std::vector<char> bytes = call_isolated(
      [] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        return std::vector<char>(200000, 'x');  // larger than a pipe buffer
      },
      ErrorCategory::Geometry, "test", 60.0);
  EXPECT_EQ(bytes.size(), 200000u);
}

// A closed regular n-gon prism, circumradius 0.5 m, z0..z1, as make_cylinder.py writes it.
fs::path write_prism(const fs::path& dir, int n, double z0, double z1) {
  const fs::path p = dir / ("prism" + std::to_string(n) + ".obj");
  std::ofstream s(p);
  s.precision(17);
  for (const double z : {z0, z1})
    for (int k = 0; k < n; ++k)
      s << "v " << 0.5 * std::cos(2 * std::numbers::pi * k / n) << ' ' << 0.5 * std::sin(2 * std::numbers::pi * k / n) << ' '
        << z << '\n';
  s << "v 0 0 " << z0 << "\nv 0 0 " << z1 << '\n';
  const int lo = 1, hi = n + 1, cb = 2 * n + 1, ct = 2 * n + 2;
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    s << "f " << lo + k << ' ' << lo + k1 << ' ' << hi + k1 << "\nf " << lo + k << ' ' << hi + k1 << ' ' << hi + k << '\n';
    s << "f " << cb << ' ' << lo + k1 << ' ' << lo + k << "\nf " << ct << ' ' << hi + k << ' ' << hi + k1 << '\n';
  }
  return p;
}

class PrismEnclosure : public ::testing::Test {
protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("vst_tetgen_failure_test_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Case prism_case(int n) const {
    Case c = test::room({0, 0, 0}, {1, 1, 1}, 0.25);
    c.enclosures.clear();
    c.mesh.where = SourceLocation("coaxial.toml", 3, 0, "mesh");
    GeometryFile g;
    g.name = "cylinder";
    g.file = write_prism(dir_, n, 0.0, 0.5);
    g.role = GeometryFile::Role::Enclosure;
    g.material = "wall";
    c.geometry.push_back(g);
    return c;
  }
  fs::path dir_;
};

// Meshes the prism or, where TetGen fails on it, reports that as vst::Error(Geometry) naming
// the case file; either way the test process survives.
void expect_mesh_or_geometry_error(const Case& c) {
  const BoundarySurface b = build_boundary(c);
  try {
    const TetMesh m = tetrahedralise(b, c.mesh);
    double volume = 0;
    for (std::size_t t = 0; t < m.num_tets(); ++t) volume += m.tet_volume(t);
    test::expect_relative_near(volume, b.exact_volume, 1e-9, "tet volume");
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::Geometry) << e.what();
    EXPECT_NE(std::string(e.what()).find("coaxial.toml"), std::string::npos) << e.what();
  }
}

TEST_F(PrismEnclosure, Prism96NeverKillsTheProcess) { expect_mesh_or_geometry_error(prism_case(96)); }
TEST_F(PrismEnclosure, Prism80NeverKillsTheProcess) { expect_mesh_or_geometry_error(prism_case(80)); }

// Meshes c and checks that the tets fill the exact fluid volume.
void expect_meshes_exactly(const Case& c) {
  const BoundarySurface b = build_boundary(c);
  const TetMesh m = tetrahedralise(b, c.mesh);
  double volume = 0;
  for (std::size_t t = 0; t < m.num_tets(); ++t) volume += m.tet_volume(t);
  test::expect_relative_near(volume, b.exact_volume, 1e-9, "tet volume");
  EXPECT_GT(m.num_tets(), 100u);
}

// The plain 96-gon prism remeshed to 0.125 m, on which TetGen aborted in fillcavity() while
// each remeshed triangle was a facet of its own (the remesher's vertices lie ~1e-17 m off the
// slanted side planes): with the triangles of a slanted surface merged into one facet it
// meshes.
TEST_F(PrismEnclosure, RemeshedPrism96Meshes) { expect_meshes_exactly(prism_case(96)); }

// The 96-gon prism cut by two obstruction boxes: the booleans give a pair of points 5.7e-17 m
// apart (a box face's diagonal crossing a prism edge) on which TetGen failed an insphere_s()
// assertion for N = 32, 64, 80, 96; merged into one point the case meshes.
TEST_F(PrismEnclosure, PrismCutByBoxesMeshes) {
  for (const int n : {32, 96}) {
    Case c = prism_case(n);
    c.obstructions.push_back(test::box("a", {0.3, -0.1, 0.0}, {0.7, 0.1, 0.3}, "wall"));
    c.obstructions.push_back(test::box("b", {-0.2, -0.2, 0.2}, {0.1, 0.15, 0.35}, "wall"));
    SCOPED_TRACE("n = " + std::to_string(n));
    expect_meshes_exactly(c);
  }
}

// A 64-gon column (r 0.3 m) from floor to ceiling of a 6 x 4 x 3 m room, boundary remeshed
// to 0.25 m: as separate facets TetGen 1.5.0's quality refinement looped forever in
// repairbadtets() on this surface (> 10 min, no progress); merged, it meshes in about a
// second. The time limit must not be what ends it.
TEST_F(PrismEnclosure, A64GonColumnMeshes) {
  Case c = test::room({0, 0, 0}, {6, 4, 3}, 0.5);
  c.mesh.where = SourceLocation("column.toml", 3, 0, "mesh");
  c.mesh.tetgen_time_limit = 120;
  const fs::path obj = dir_ / "column64.obj";
  {
    std::ofstream s(obj);
    s.precision(17);
    const int n = 64;
    for (const double z : {0.0, 3.0})
      for (int k = 0; k < n; ++k)
        s << "v " << 3 + 0.3 * std::cos(2 * std::numbers::pi * k / n) << ' '
          << 2 + 0.3 * std::sin(2 * std::numbers::pi * k / n) << ' ' << z << '\n';
    for (int k = 0; k < n; ++k) {
      const int a = 1 + k, b = 1 + (k + 1) % n;
      s << "f " << a << ' ' << b << ' ' << b + n << "\nf " << a << ' ' << b + n << ' ' << a + n << '\n';
    }
    for (int k = 1; k < n - 1; ++k)
      s << "f 1 " << k + 2 << ' ' << k + 1 << "\nf " << 1 + n << ' ' << k + 1 + n << ' ' << k + 2 + n << '\n';
  }
  GeometryFile g;
  g.name = "column";
  g.file = obj;
  g.role = GeometryFile::Role::Obstruction;
  g.material = "wall";
  c.geometry.push_back(g);
  expect_meshes_exactly(c);
}

}  // namespace
}  // namespace vst::mesh
