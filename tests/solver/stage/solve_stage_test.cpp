// The solver stage's frames one at a time (solve_stage.h, issue 19): frames solved alone, or a solve cut short and
// resumed, give the file an uninterrupted solve gives, bit for bit (the solve is deterministic);
// frames of other settings or of another medium are never mixed in, and a refused request
// leaves the file as it was.
#include "solver/stage/solve_stage.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>
#include <stdexcept>

#include "core/case.h"
#include "core/error.h"
#include "solver/stage/solve_key.h"
#include "tests/solver/direct/scenes.h"
#include "tests/solver/stage/box_scene.h"

namespace vst::solver {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vst_resume_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The solver's metrics but its timings, by name.
std::map<std::string, double> solver_figures(const FrameReport& r) {
  std::map<std::string, double> out;
  for (const auto& [name, value] : r.metrics)
    if (!name.starts_with("seconds")) out[name] = value;
  return out;
}

// Same times, fields bit for bit, and the reports of the solve itself (timings aside).
void expect_same_frames(const SolutionFile& a, const SolutionFile& b) {
  ASSERT_EQ(a.solution.frames.size(), b.solution.frames.size());
  ASSERT_EQ(a.reports.size(), b.reports.size());
  for (std::size_t i = 0; i < a.solution.frames.size(); ++i) {
    const FrameSolution &x = a.solution.frames[i], &y = b.solution.frames[i];
    EXPECT_EQ(x.time, y.time) << i;
    EXPECT_EQ(x.patch_radiance, y.patch_radiance) << i;
    EXPECT_EQ(x.patch_irradiance, y.patch_irradiance) << i;
    EXPECT_EQ(x.tet_source, y.tet_source) << i;
    EXPECT_EQ(x.tet_fluence, y.tet_fluence) << i;
    EXPECT_EQ(x.tet_flux, y.tet_flux) << i;
    EXPECT_EQ(a.reports[i].iterations, b.reports[i].iterations) << i;
    EXPECT_EQ(a.reports[i].residual, b.reports[i].residual) << i;
    EXPECT_EQ(a.reports[i].energy_rel_error, b.reports[i].energy_rel_error) << i;
    EXPECT_EQ(a.reports[i].medium_hash, b.reports[i].medium_hash) << i;
    EXPECT_EQ(solver_figures(a.reports[i]), solver_figures(b.reports[i])) << i;
  }
  EXPECT_EQ(a.provenance.at("stage_key"), b.provenance.at("stage_key"));
}

SolveRequest at(double t) {
  SolveRequest r;
  r.frame = t;
  return r;
}

// The uninterrupted solve every test compares with, made once.
const SolutionFile& full_solve() {
  static const SolutionFile full = [] {
    const fs::path d = temp_dir("full");
    const SolveReport rep = run_solver_stage(box_case(), box_file(), d, nullptr);
    EXPECT_EQ(rep.solved, (std::vector<double>{0.0, 10.0, 20.0}));
    SolutionFile s = read_solution_file(d / "solution.h5");
    fs::remove_all(d);
    return s;
  }();
  return full;
}

#define SKIP_WITHOUT_ZONE()                                                 \
  if (!method_available(SolverMethod::Zone)) GTEST_SKIP() << "zone solver not built"

TEST(Resume, FramesSolvedOneByOneEqualAFullSolve) {
  SKIP_WITHOUT_ZONE();
  const SolutionFile& full = full_solve();
  ASSERT_EQ(full.solution.frames.size(), 3u);
  EXPECT_NE(full.solution.frames[0].tet_fluence, full.solution.frames[2].tet_fluence);  // the frames differ
  const fs::path d = temp_dir("one_by_one");
  const Case c = box_case();
  const mesh::MeshFile m = box_file();
  // Out of order, and the last one twice: it is replaced, not added again.
  for (double t : {20.0, 0.0, 10.0, 20.0}) {
    const SolveReport r = run_solver_stage(c, m, d, nullptr, at(t));
    EXPECT_EQ(r.solved, std::vector<double>{t});
  }
  // 9 s selects the nearest frame, 10 s.
  EXPECT_EQ(run_solver_stage(c, m, d, nullptr, at(9.0)).solved, std::vector<double>{10.0});
  expect_same_frames(read_solution_file(d / "solution.h5"), full);
  fs::remove_all(d);
}

// Throws when the stage begins writing solution.h5 for the n-th time: the process "dies" after
// the frame before was written, with the next one solved but not stored.
struct KillAtWrite : ProgressSink {
  int writes_left;
  explicit KillAtWrite(int n) : writes_left(n) {}
  void begin(const std::string& step, std::size_t) override {
    if (step.rfind("writing", 0) == 0 && --writes_left == 0) throw std::runtime_error("killed");
  }
  void advance(std::size_t) override {}
  void end() override {}
};

TEST(Resume, ASolveCutShortResumesToTheUninterruptedFile) {
  SKIP_WITHOUT_ZONE();
  const fs::path d = temp_dir("killed");
  const Case c = box_case();
  const mesh::MeshFile m = box_file();
  KillAtWrite kill(3);
  EXPECT_THROW(run_solver_stage(c, m, d, &kill), std::runtime_error);
  // Two frames were finished and are in the file; the third was lost with the "process".
  const SolutionFile partial = read_solution_file(d / "solution.h5");
  ASSERT_EQ(partial.solution.frames.size(), 2u);
  EXPECT_EQ(partial.solution.frames[1].time, 10.0);
  SolveRequest resume;
  resume.resume = true;
  SolutionFile in_memory;
  const SolveReport r = run_solver_stage(c, m, d, nullptr, resume, &in_memory);
  EXPECT_EQ(r.reused, (std::vector<double>{0.0, 10.0}));
  EXPECT_EQ(r.solved, std::vector<double>{20.0});
  const SolutionFile resumed = read_solution_file(d / "solution.h5");
  expect_same_frames(resumed, full_solve());
  expect_same_frames(in_memory, resumed);  // what `vst run` projects is what the file holds
  // Nothing left to do: nothing solved, the file untouched.
  const std::string before = bytes(d / "solution.h5");
  EXPECT_TRUE(run_solver_stage(c, m, d, nullptr, resume).solved.empty());
  EXPECT_TRUE(bytes(d / "solution.h5") == before);
  fs::remove_all(d);
}

TEST(Resume, OtherSettingsAreRefusedAndTheFileIsLeftAlone) {
  SKIP_WITHOUT_ZONE();
  const fs::path d = temp_dir("settings");
  const mesh::MeshFile m = box_file();
  run_solver_stage(box_case(), m, d, nullptr, at(0.0));
  const std::string before = bytes(d / "solution.h5");
  SolveRequest resume;
  resume.resume = true;
  for (const auto& [override_, needle] : std::vector<std::pair<std::string, std::string>>{
           {"medium.albedo=0.4", "medium.albedo (0.5 before, 0.4 now)"},
           {"solver.tolerance=1e-8", "solver.tolerance (not set before, 1e-08 now)"},
           {"light.0.intensity=100", "light.0.intensity (200 before, 100 now)"}}) {
    for (const SolveRequest& request : {at(10.0), resume}) {
      try {
        run_solver_stage(box_case({override_}), m, d, nullptr, request);
        ADD_FAILURE() << override_;
      } catch (const Error& e) {
        EXPECT_EQ(e.category(), ErrorCategory::Io);
        EXPECT_EQ(e.where().file, (d / "solution.h5").string());
        EXPECT_NE(e.message().find("was solved with other settings: " + needle), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("--overwrite"), std::string::npos) << e.message();
      }
      EXPECT_TRUE(bytes(d / "solution.h5") == before) << override_;
    }
  }
  // What only the projection reads is not a setting of the solve.
  // So are the emergency-lighting rules (issue 18): every light is on in the solve.
  const Case view_only = box_case({"camera.view.fov=30", "output.compression=4", "title=\"other\"",
                                   "rules.indirect_grid=8", "light.0.emergency=true"});
  EXPECT_EQ(solve_key(view_only, m), solve_key(box_case(), m));
  EXPECT_EQ(run_solver_stage(view_only, m, d, nullptr, at(10.0)).solved, std::vector<double>{10.0});
  EXPECT_EQ(read_solution_file(d / "solution.h5").solution.frames.size(), 2u);
  // --overwrite: a new file, holding only what this request solved.
  SolveRequest replace = at(20.0);
  replace.overwrite = true;
  run_solver_stage(box_case({"medium.albedo=0.4"}), m, d, nullptr, replace);
  const SolutionFile fresh = read_solution_file(d / "solution.h5");
  ASSERT_EQ(fresh.solution.frames.size(), 1u);
  EXPECT_EQ(fresh.solution.frames[0].time, 20.0);
  EXPECT_NE(fresh.solution.frames[0].tet_fluence, full_solve().solution.frames[2].tet_fluence);
  fs::remove_all(d);
}

TEST(Resume, AFrameSolvedFromAnotherMediumIsNotReused) {
  SKIP_WITHOUT_ZONE();
  const fs::path d = temp_dir("medium");
  const Case c = box_case();
  mesh::MeshFile m = box_file();
  run_solver_stage(c, m, d, nullptr, at(10.0));
  const std::string before = bytes(d / "solution.h5");
  m.medium_frames[1][5] *= 1.001;  // mesh.h5 made again from other smoke at t = 10 s
  SolveRequest resume;
  resume.resume = true;
  try {
    run_solver_stage(c, m, d, nullptr, resume);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("was solved from another medium at t = 10 s"), std::string::npos) << e.message();
  }
  EXPECT_TRUE(bytes(d / "solution.h5") == before);
  // Another frame's medium does not matter to this frame.
  m = box_file();
  m.medium_frames[2][5] *= 1.001;
  EXPECT_EQ(run_solver_stage(c, m, d, nullptr, resume).reused, std::vector<double>{10.0});
  fs::remove_all(d);
}

TEST(Resume, AFrameTimeOutsideTheMediumIsAUsageError) {
  SKIP_WITHOUT_ZONE();
  const fs::path d = temp_dir("outside");
  for (double t : {25.1, 1e6}) {
    try {
      run_solver_stage(box_case(), box_file(), d, nullptr, at(t));
      ADD_FAILURE() << t;
    } catch (const Error& e) {
      EXPECT_EQ(e.category(), ErrorCategory::Usage);
      EXPECT_EQ(e.where().key, "--frame");
      EXPECT_NE(e.message().find("the medium has 3 frames, t = 0 .. 20 s"), std::string::npos) << e.message();
    }
  }
  EXPECT_FALSE(fs::exists(d / "solution.h5"));
  // Within half a spacing of the last frame: that frame.
  EXPECT_EQ(mesh::medium_frame_at(box_file(), 24.9), 2u);
  mesh::MeshFile one = box_file();
  one.medium_times = {10.0};
  EXPECT_EQ(mesh::medium_frame_at(one, 10.0), 0u);
  EXPECT_THROW(mesh::medium_frame_at(one, 11.0), Error);
  fs::remove_all(d);
}

}  // namespace
}  // namespace vst::solver
