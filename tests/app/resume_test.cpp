// Frames one at a time as a user meets them (issue 19): `vst solve --frame T` adds one frame to
// solution.h5, `vst project` refuses frames the solution lacks, `vst run --resume` reuses the
// mesh and the solved frames and gives what an uninterrupted run gives; other settings are
// refused with exit 5 naming the file and what differs, and leave the files as they were.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

#include "mesh/io/mesh_file.h"
#include "solver/stage/solution_file.h"
#include "tests/app/cli_run.h"
#include "tests/app/frames_case.h"

namespace fs = std::filesystem;

namespace {

using vst::testing::CliRun;
using vst::testing::run_vst;
fs::path temp_dir(const std::string& name) { return vst::testing::temp_dir("vst_resume_cli", name); }

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<double> times_of(const fs::path& h5) {
  std::vector<double> t;
  for (const auto& f : vst::solver::read_solution_file(h5).solution.frames) t.push_back(f.time);
  return t;
}

bool has(const CliRun& r, const std::string& needle) { return r.output.find(needle) != std::string::npos; }

// Every frame of `a` equals `b`'s bit for bit.
void expect_same_frames(const fs::path& a, const fs::path& b) {
  const auto x = vst::solver::read_solution_file(a), y = vst::solver::read_solution_file(b);
  ASSERT_EQ(x.solution.frames.size(), y.solution.frames.size());
  for (std::size_t i = 0; i < x.solution.frames.size(); ++i) {
    const auto &p = x.solution.frames[i], &q = y.solution.frames[i];
    EXPECT_EQ(p.time, q.time);
    EXPECT_EQ(p.patch_radiance, q.patch_radiance) << i;
    EXPECT_EQ(p.tet_source, q.tet_source) << i;
    EXPECT_EQ(p.tet_fluence, q.tet_fluence) << i;
    EXPECT_EQ(p.tet_flux, q.tet_flux) << i;
  }
}

}  // namespace

TEST(ResumeCli, SolveFrameAddsOneFrameAndTheProjectionTakesOnlyThose) {
  const fs::path d = temp_dir("frames");
  const std::string c = vst::testing::write_frames_case(d, {0, 10, 20}).string();
  const fs::path h5 = d / "out" / "solution.h5";
  ASSERT_EQ(run_vst("mesh -q " + c).status, 0);
  const CliRun one = run_vst("solve -q --frame 10 " + c);
  ASSERT_EQ(one.status, 0) << one.output;
  EXPECT_EQ(times_of(h5), std::vector<double>{10});
  // The projection takes no frame's light for another's.
  const CliRun partial = run_vst("project -q " + c);
  EXPECT_EQ(partial.status, 1) << partial.output;
  EXPECT_TRUE(has(partial, "the solution holds no frame t = 0 s (it holds t = 10 s)")) << partial.output;
  EXPECT_FALSE(fs::exists(d / "out" / "metrics.json"));
  const CliRun one_view = run_vst("project -q --frame 10 " + c);
  EXPECT_EQ(one_view.status, 0) << one_view.output;
  EXPECT_TRUE(fs::exists(d / "out" / "images" / "view_f0001.exr"));
  // Another frame joins it, in time order; 1 s selects the nearest frame, t = 0.
  const CliRun two = run_vst("solve -q --frame 1 " + c);
  ASSERT_EQ(two.status, 0) << two.output;
  EXPECT_TRUE(has(two, "holds 1 frame(s) of these settings (t = 10 s); adding t = 0 s")) << two.output;
  EXPECT_EQ(times_of(h5), (std::vector<double>{0, 10}));
  // A time outside the medium's frames: exit 1, nothing written.
  const std::string before = bytes(h5);
  const CliRun outside = run_vst("solve -q --frame 99 " + c);
  EXPECT_EQ(outside.status, 1) << outside.output;
  EXPECT_TRUE(has(outside, "no medium frame near t = 99 s: the medium has 3 frames, t = 0 .. 20 s")) << outside.output;
  EXPECT_EQ(run_vst("solve -q --frame -1 " + c).status, 1);
  // Without --frame or --resume a solve still refuses to replace the file.
  EXPECT_EQ(run_vst("solve -q " + c).status, 5);
  EXPECT_TRUE(bytes(h5) == before);
  fs::remove_all(d);
}

TEST(ResumeCli, RunResumeGivesWhatAnUninterruptedRunGives) {
  const fs::path d = temp_dir("resume");
  const std::string c = vst::testing::write_frames_case(d, {0, 10, 20}).string();
  const fs::path h5 = d / "out" / "solution.h5";
  // What a run killed during its third frame leaves (frames are written one by one).
  ASSERT_EQ(run_vst("mesh -q " + c).status, 0);
  ASSERT_EQ(run_vst("solve -q --frame 0 " + c).status, 0);
  ASSERT_EQ(run_vst("solve -q --frame 10 " + c).status, 0);
  // The mesh and both frames reused, the third solved, then the projection (it replaces any
  // earlier one: no --overwrite needed).
  const CliRun resume = run_vst("run -q --resume " + c);
  ASSERT_EQ(resume.status, 0) << resume.output;
  EXPECT_TRUE(has(resume, "mesh.h5 was made from the case's mesh settings: reused")) << resume.output;
  EXPECT_TRUE(has(resume, "resume: 2 of 3 frame(s) already solved (t = 0, 10 s), solving 1")) << resume.output;
  EXPECT_EQ(resume.output.find("solve zone frame t = 0 s"), std::string::npos) << resume.output;
  EXPECT_TRUE(has(resume, "solve zone frame t = 20 s")) << resume.output;
  EXPECT_TRUE(fs::exists(d / "out" / "metrics.json"));
  EXPECT_TRUE(fs::exists(d / "out" / "images" / "view_f0002.exr"));
  const CliRun full = run_vst("run -q -o " + (d / "full").string() + " " + c);
  ASSERT_EQ(full.status, 0) << full.output;
  expect_same_frames(h5, d / "full" / "solution.h5");
  EXPECT_EQ(vst::solver::mesh_fingerprint(vst::mesh::read_mesh_file(d / "out" / "mesh.h5").mesh),
            vst::solver::mesh_fingerprint(vst::mesh::read_mesh_file(d / "full" / "mesh.h5").mesh));
  // Everything done: a resume solves nothing and leaves solution.h5 alone.
  const std::string done = bytes(h5);
  const CliRun again = run_vst("solve -q --resume " + c);
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_TRUE(has(again, "resume: 3 of 3 frame(s) already solved (t = 0, 10, 20 s), solving 0")) << again.output;
  EXPECT_TRUE(bytes(h5) == done);
  fs::remove_all(d);
}

TEST(ResumeCli, OtherSettingsAreRefusedAndChangeNothing) {
  const fs::path d = temp_dir("settings");
  const std::string c = vst::testing::write_frames_case(d, {0, 10}).string();
  const fs::path mesh = d / "out" / "mesh.h5", h5 = d / "out" / "solution.h5";
  ASSERT_EQ(run_vst("mesh -q " + c).status, 0);
  ASSERT_EQ(run_vst("solve -q --frame 0 " + c).status, 0);
  const std::string mesh_before = bytes(mesh), h5_before = bytes(h5);
  // A solver setting: the frame is not added to a file of other settings.
  for (const std::string& args : {std::string("solve -q --frame 10 -D medium.albedo=0.4 "),
                                  std::string("solve -q --resume -D medium.albedo=0.4 "),
                                  std::string("run -q --resume -D medium.albedo=0.4 ")}) {
    const CliRun r = run_vst(args + c);
    EXPECT_EQ(r.status, 5) << args << "\n" << r.output;
    EXPECT_TRUE(has(r, h5.string() + " was solved with other settings: medium.albedo (0.5 before, 0.4 now)"))
        << r.output;
    EXPECT_TRUE(has(r, "--overwrite")) << r.output;
    EXPECT_TRUE(bytes(h5) == h5_before) << args;
  }
  // A mesh setting: vst run --resume refuses before any stage runs.
  const CliRun remesh = run_vst("run -q --resume -D mesh.max_tet_volume=0.02 " + c);
  EXPECT_EQ(remesh.status, 5) << remesh.output;
  EXPECT_TRUE(has(remesh, "mesh.h5 was made from other settings (mesh.max_tet_volume (0.01 before, 0.02 now))"))
      << remesh.output;
  EXPECT_TRUE(bytes(mesh) == mesh_before);
  EXPECT_TRUE(bytes(h5) == h5_before);
  // What only the projection reads changes nothing of the solve: the frame joins the file.
  const CliRun view = run_vst("solve -q --frame 10 -D camera.view.fov=40 " + c);
  EXPECT_EQ(view.status, 0) << view.output;
  EXPECT_EQ(times_of(h5), (std::vector<double>{0, 10}));
  // --overwrite: the other settings' file is replaced, and the log says why.
  const CliRun forced = run_vst("solve -q --frame 10 --overwrite -D medium.albedo=0.4 " + c);
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_TRUE(has(forced, "its frames are not reused; starting a new file (--overwrite)")) << forced.output;
  EXPECT_EQ(times_of(h5), std::vector<double>{10});
  fs::remove_all(d);
}
