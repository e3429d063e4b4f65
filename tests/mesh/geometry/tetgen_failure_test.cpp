// A TetGen failure never kills vst: call_isolated() turns a crash (abort, segfault) of the
// work it runs into vst::Error, and tetrahedralise() runs TetGen that way. Regression for the
// 96-gon prism enclosure (validation/cases/zone_coaxial_disks) on which libtet 1.5.0 aborted
// in fillcavity() (assertion `searchtet.tet != midface->tet'), killing vst without a message.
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
  const std::vector<char> bytes = call_isolated([] { return std::vector<char>{'o', 'k', '\0', 'x'}; }, ErrorCategory::Geometry, "test");
  EXPECT_EQ(bytes, (std::vector<char>{'o', 'k', '\0', 'x'}));
}

TEST(IsolatedCall, AnAbortBecomesAnError) {
  const auto [category, message] = error_of([] {
    call_isolated([]() -> std::vector<char> { std::abort(); }, ErrorCategory::Geometry, "the library");
  });
  EXPECT_EQ(category, ErrorCategory::Geometry);
  EXPECT_NE(message.find("the library crashed"), std::string::npos) << message;
  EXPECT_NE(message.find("assertion"), std::string::npos) << message;
}

TEST(IsolatedCall, ASegfaultBecomesAnError) {
  const auto [category, message] = error_of([] {
    call_isolated([]() -> std::vector<char> { std::raise(SIGSEGV); return {}; }, ErrorCategory::Numerical, "the solver");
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
    call_isolated([]() -> std::vector<char> { throw Error(ErrorCategory::CaseFile, "bad value", SourceLocation("case.toml", 7, 0, "mesh.x")); },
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
      s << "v " << 0.5 * std::cos(2 * std::numbers::pi * k / n) << ' ' << 0.5 * std::sin(2 * std::numbers::pi * k / n) << ' ' << z << '\n';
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

// The boundary surface whose TetGen run aborted before (plain 96-gon prism, remeshed to
// 0.125 m): now a vst::Error(Geometry) that names the case and the TetGen run.
TEST_F(PrismEnclosure, TetgenAbortIsAGeometryError) {
  const Case c = prism_case(96);
  const BoundarySurface b = build_boundary(c);
  bool meshed = false;
  try {
    (void)tetrahedralise(b, c.mesh);
    meshed = true;
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::Geometry);
    EXPECT_NE(std::string(e.what()).find("TetGen"), std::string::npos) << e.what();
  }
  if (meshed) GTEST_SKIP() << "TetGen meshes this surface now; the abort path is covered by IsolatedCall";
}

// A 64-gon column (r 0.3 m) from floor to ceiling of a 6 x 4 x 3 m room, boundary remeshed
// to 0.25 m: TetGen 1.5.0's quality refinement loops forever in repairbadtets() on this
// surface (found 2026-12-15; > 10 min, no progress). Under a time limit that is a
// vst::Error(Geometry) naming the case and the limit, and the test returns.
TEST_F(PrismEnclosure, ALoopingTetgenIsStoppedByTheTimeLimit) {
  Case c = test::room({0, 0, 0}, {6, 4, 3}, 0.5);
  c.mesh.where = SourceLocation("column.toml", 3, 0, "mesh");
  c.mesh.tetgen_time_limit = 5;
  const fs::path obj = dir_ / "column64.obj";
  {
    std::ofstream s(obj);
    s.precision(17);
    const int n = 64;
    for (const double z : {0.0, 3.0})
      for (int k = 0; k < n; ++k)
        s << "v " << 3 + 0.3 * std::cos(2 * std::numbers::pi * k / n) << ' ' << 2 + 0.3 * std::sin(2 * std::numbers::pi * k / n) << ' ' << z << '\n';
    for (int k = 0; k < n; ++k) {
      const int a = 1 + k, b = 1 + (k + 1) % n;
      s << "f " << a << ' ' << b << ' ' << b + n << "\nf " << a << ' ' << b + n << ' ' << a + n << '\n';
    }
    for (int k = 1; k < n - 1; ++k) s << "f 1 " << k + 2 << ' ' << k + 1 << "\nf " << 1 + n << ' ' << k + 1 + n << ' ' << k + 2 + n << '\n';
  }
  GeometryFile g;
  g.name = "column";
  g.file = obj;
  g.role = GeometryFile::Role::Obstruction;
  g.material = "wall";
  c.geometry.push_back(g);
  const BoundarySurface b = build_boundary(c);
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)tetrahedralise(b, c.mesh);
    GTEST_SKIP() << "TetGen meshes this surface now; the time limit is covered by IsolatedCall";
  } catch (const Error& e) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(e.category(), ErrorCategory::Geometry);
    EXPECT_NE(std::string(e.what()).find("column.toml"), std::string::npos) << e.what();
    EXPECT_LT(seconds, 60.0);
  }
}

}  // namespace
}  // namespace vst::mesh
