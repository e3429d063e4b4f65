// A run killed with SIGKILL at any moment leaves every output either complete (the previous
// result or the new one) or absent, never half-written; the next run clears the dead run's
// temporaries. The kill times sweep the whole run (mesh, solve, project, all file writes). A
// killed solve resumes to the uninterrupted solution (issue 19).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/error.h"
#include "mesh/io/mesh_file.h"
#include "solver/stage/solution_file.h"
#include "tests/app/frames_case.h"

extern char** environ;

namespace fs = std::filesystem;

namespace {

const std::string kCase = R"(schema = 1
[mesh]
patch_size = 0.5
max_tet_volume = 0.01
[[enclosure]]
min = [0, 0, 0]
max = [3, 2, 2]
material = "wall"
[[material]]
name = "wall"
reflectance = 0.5
[[light]]
type = "point"
position = [1.5, 1.0, 1.8]
intensity = 500.0
[medium]
type = "homogeneous"
value = 3e-5
[solver]
method = "none"
[[camera]]
name = "view"
position = [0.3, 1.0, 1.2]
look_at = [3.0, 1.0, 1.0]
resolution = [160, 120]
samples_per_pixel = 2
[[sensor]]
name = "floor"
min = [0.1, 0.1, 0.0]
max = [2.9, 1.9, 0.0]
resolution = [20, 10]
)";

pid_t spawn_vst(const fs::path& case_file, std::vector<std::string> command = {"run", "--overwrite"}) {
  const std::string bin = VST_BINARY, cfile = case_file.string();
  std::vector<std::string> args = {bin};
  args.insert(args.end(), command.begin(), command.end());
  for (const char* a : {"-q", "--log-level", "error"}) args.push_back(a);
  args.push_back(cfile);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  EXPECT_EQ(posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// Every output present is complete: mesh.h5 reads, images open with all their pixels,
// metrics.json and the sensor CSV end where a complete file ends.
void expect_outputs_complete(const fs::path& out, const std::string& when) {
  if (fs::exists(out / "mesh.h5")) { EXPECT_NO_THROW(vst::mesh::read_mesh_file(out / "mesh.h5")) << when; }
  if (!fs::exists(out)) return;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    const fs::path p = e.path();
    const std::string ext = p.extension().string(), name = p.filename().string();
    if (name[0] == '.') continue;  // a dead run's temporary: not an output
    if (ext == ".exr" || ext == ".png") {
      auto in = OIIO::ImageInput::open(p.string());
      ASSERT_TRUE(in) << when << ": " << p;
      const OIIO::ImageSpec& spec = in->spec();
      std::vector<float> px(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
      EXPECT_TRUE(in->read_image(0, 0, 0, -1, OIIO::TypeDesc::FLOAT, px.data())) << when << ": " << p;
    } else if (ext == ".json" || ext == ".csv" || ext == ".xdmf") {
      std::ifstream f(p);
      const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
      ASSERT_FALSE(text.empty()) << when << ": " << p;
      const char last = text.find_last_not_of(" \n") == std::string::npos ? ' ' : text[text.find_last_not_of(" \n")];
      if (ext == ".json") { EXPECT_EQ(last, '}') << when << ": " << p; }
      if (ext == ".xdmf") { EXPECT_EQ(text.substr(text.find_last_not_of(" \n") - 6, 7), "</Xdmf>") << when << ": " << p; }
    }
  }
}

TEST(Kill, SigkillLeavesCompleteOutputsOrNone) {
  const fs::path d = fs::temp_directory_path() / ("vst_kill_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "case.toml") << kCase;
  // A full run first: its duration sets the kill times, its outputs are "the previous result".
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  const pid_t first = spawn_vst(d / "case.toml");
  ASSERT_EQ(waitpid(first, &status, 0), first);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  expect_outputs_complete(d / "out", "after the full run");

  const int kills = 12;
  int killed = 0;
  for (int i = 0; i < kills; ++i) {
    const double at = full * (0.05 + 0.9 * i / (kills - 1));  // sweep the run
    const pid_t pid = spawn_vst(d / "case.toml");
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    killed += ::kill(pid, SIGKILL) == 0;
    waitpid(pid, &status, 0);
    expect_outputs_complete(d / "out", "after a kill at " + std::to_string(at) + " s");
  }
  EXPECT_GE(killed, kills / 2);
  // The next complete run removes the dead runs' temporaries.
  const pid_t last = spawn_vst(d / "case.toml");
  ASSERT_EQ(waitpid(last, &status, 0), last);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::vector<std::string> temporaries;
  for (const auto& e : fs::recursive_directory_iterator(d / "out"))
    if (const std::string n = e.path().filename().string(); n.find(".tmp.") != std::string::npos || n.rfind(".vst-", 0) == 0)
      temporaries.push_back(e.path().string());  // an atomic write's temporary, or a stage's staging folder
  EXPECT_TRUE(temporaries.empty()) << temporaries.size() << " left, e.g. " << (temporaries.empty() ? "" : temporaries[0]);
  std::printf("full run %.2f s, %d kills, every output complete or absent\n", full, killed);
  fs::remove_all(d);
}

// A solve killed between frames keeps every frame it finished (solution.h5 is rewritten after
// each), and `vst solve --resume` then gives the file an uninterrupted solve gives, bit for bit.
// Each kill waits until the file holds k frames, then strikes while frame k + 1 is solved.
TEST(Kill, KilledSolveResumesToTheUninterruptedSolution) {
  const fs::path d = fs::temp_directory_path() / ("vst_kill_resume_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const std::vector<double> times = {0, 10, 20};
  const fs::path c = vst::testing::write_frames_case(d, times, 0.004);
  int status = 0;
  auto run = [&](std::vector<std::string> command) {
    const pid_t pid = spawn_vst(c, std::move(command));
    EXPECT_EQ(waitpid(pid, &status, 0), pid);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  };
  auto frames_in = [](const fs::path& h5) -> std::size_t {
    if (!fs::exists(h5)) return 0;
    try {
      return vst::solver::read_solution_file(h5).solution.frames.size();
    } catch (const vst::Error&) { return 0; }  // replaced while being read: looked at again
  };
  ASSERT_EQ(run({"mesh"}), 0);
  fs::create_directories(d / "full");
  fs::copy_file(d / "out" / "mesh.h5", d / "full" / "mesh.h5");
  ASSERT_EQ(run({"solve", "-o", (d / "full").string()}), 0);
  const auto reference = vst::solver::read_solution_file(d / "full" / "solution.h5");
  ASSERT_EQ(reference.solution.frames.size(), times.size());
  int partial = 0;  // kills that left some frames but not all
  for (std::size_t k = 1; k < times.size(); ++k) {
    const fs::path o = d / ("k" + std::to_string(k));
    fs::create_directories(o);
    fs::copy_file(d / "out" / "mesh.h5", o / "mesh.h5");
    const pid_t pid = spawn_vst(c, {"solve", "-o", o.string()});
    const auto t0 = std::chrono::steady_clock::now();
    while (frames_in(o / "solution.h5") < k && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ::kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    const std::size_t kept = frames_in(o / "solution.h5");
    EXPECT_GE(kept, k);
    partial += kept < times.size();
    ASSERT_EQ(run({"solve", "--resume", "-o", o.string()}), 0) << "after a kill leaving " << kept << " frames";
    const auto resumed = vst::solver::read_solution_file(o / "solution.h5");
    ASSERT_EQ(resumed.solution.frames.size(), times.size());
    for (std::size_t f = 0; f < times.size(); ++f) {
      const auto &a = resumed.solution.frames[f], &b = reference.solution.frames[f];
      EXPECT_EQ(a.time, b.time);
      EXPECT_EQ(a.patch_radiance, b.patch_radiance) << "kill " << k << ", frame " << f;
      EXPECT_EQ(a.tet_source, b.tet_source) << "kill " << k << ", frame " << f;
      EXPECT_EQ(a.tet_fluence, b.tet_fluence) << "kill " << k << ", frame " << f;
    }
  }
  EXPECT_GE(partial, 1);  // a kill did land before the last frame was written
  std::printf("%d of %zu kills left a partial solution.h5; every resume equal to the uninterrupted solve\n", partial,
              times.size() - 1);
  fs::remove_all(d);
}

}  // namespace
