// Results do not depend on the thread count or on the run: mesh.h5, solution.h5, images and
// sensor grids from `vst run` with 1 and with 2 threads, and from a repeated run, are identical
// value for value (seeds per ray, pixel and zone; reductions in a fixed order).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "mesh/io/mesh_file.h"
#include "solver/stage/solution_file.h"

namespace fs = std::filesystem;

namespace {

const std::string kCase = R"(schema = 1
[mesh]
patch_size = 0.5
max_tet_volume = 0.02
[[enclosure]]
min = [0, 0, 0]
max = [2.5, 1.5, 2]
material = "wall"
[[obstruction]]
min = [1.0, 0.0, 0.0]
max = [1.4, 0.6, 0.9]
material = "wall"
[[surface]]
name = "sign"
min = [2.5, 0.5, 1.5]
max = [2.5, 1.0, 1.7]
material = "sign"
[[material]]
name = "wall"
reflectance = [0.6, 0.5, 0.4]
[[material]]
name = "sign"
luminance = 100.0
color = [0.1, 1.0, 0.2]
[[light]]
type = "point"
position = [1.2, 0.8, 1.8]
intensity = 300.0
[medium]
type = "homogeneous"
value = 5e-5
albedo = 0.5
[[camera]]
name = "view"
position = [0.3, 0.8, 1.2]
look_at = [2.5, 0.75, 1.6]
resolution = [64, 48]
samples_per_pixel = 2
[[sensor]]
name = "floor"
min = [0.1, 0.1, 0.0]
max = [2.4, 1.4, 0.0]
resolution = [12, 8]
)";

int run(const std::string& args) {
  const std::string cmd = std::string(VST_BINARY) + " " + args + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

std::vector<float> pixels(const fs::path& p) {
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) return {};
  const auto& s = in->spec();
  std::vector<float> px(std::size_t(s.width) * std::size_t(s.height) * std::size_t(s.nchannels));
  in->read_image(0, 0, 0, -1, OIIO::TypeDesc::FLOAT, px.data());
  return px;
}

std::string text(const fs::path& p) {
  std::ifstream f(p);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

void expect_same(const fs::path& a, const fs::path& b, bool solved) {
  const auto ma = vst::mesh::read_mesh_file(a / "mesh.h5"), mb = vst::mesh::read_mesh_file(b / "mesh.h5");
  EXPECT_EQ(ma.mesh.points, mb.mesh.points);
  EXPECT_EQ(ma.mesh.tets, mb.mesh.tets);
  EXPECT_EQ(ma.mesh.boundary_face_patch, mb.mesh.boundary_face_patch);
  EXPECT_EQ(ma.medium_frames, mb.medium_frames);
  if (solved) {
    const auto sa = vst::solver::read_solution_file(a / "solution.h5"),
               sb = vst::solver::read_solution_file(b / "solution.h5");
    ASSERT_EQ(sa.solution.frames.size(), sb.solution.frames.size());
    for (std::size_t f = 0; f < sa.solution.frames.size(); ++f) {
      EXPECT_EQ(sa.solution.frames[f].patch_radiance, sb.solution.frames[f].patch_radiance);
      EXPECT_EQ(sa.solution.frames[f].tet_source, sb.solution.frames[f].tet_source);
      EXPECT_EQ(sa.solution.frames[f].tet_fluence, sb.solution.frames[f].tet_fluence);
    }
  }
  const auto pa = pixels(a / "images" / "view_f0000.exr"), pb = pixels(b / "images" / "view_f0000.exr");
  ASSERT_FALSE(pa.empty());
  EXPECT_EQ(pa, pb);
  EXPECT_EQ(text(a / "sensors" / "floor_f0000.csv"), text(b / "sensors" / "floor_f0000.csv"));
}

void check_method(const std::string& method) {
  const fs::path d = fs::temp_directory_path() / ("vst_determinism_" + method + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "case.toml") << kCase;
  const std::string c = (d / "case.toml").string(), m = " -D solver.method=" + method;
  ASSERT_EQ(run("run -q --threads 1" + m + " -o " + (d / "t1").string() + " " + c), 0);
  ASSERT_EQ(run("run -q --threads 2" + m + " -o " + (d / "t2").string() + " " + c), 0);
  ASSERT_EQ(run("run -q --threads 2" + m + " -o " + (d / "t2b").string() + " " + c), 0);
  const bool solved = method != "none";
  expect_same(d / "t1", d / "t2", solved);
  expect_same(d / "t2", d / "t2b", solved);
  fs::remove_all(d);
}

TEST(Determinism, MeshAndProjectionIndependentOfThreadsAndRuns) { check_method("none"); }
TEST(Determinism, ZoneSolveIndependentOfThreadsAndRuns) { check_method("zone"); }
TEST(Determinism, DomSolveIndependentOfThreadsAndRuns) { check_method("dom"); }

}  // namespace
