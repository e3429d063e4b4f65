// Outputs appear whole or not at all; inputs are never overwritten.
#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "core/error.h"

namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("vst_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::size_t entries(const fs::path& d) {
  return std::size_t(std::distance(fs::directory_iterator(d), fs::directory_iterator{}));
}
}  // namespace

TEST(AtomicFile, WritesWholeFile) {
  const fs::path d = temp_dir("whole");
  vst::write_text_atomically(d / "a.txt", "hello");
  EXPECT_EQ(slurp(d / "a.txt"), "hello");
  EXPECT_EQ(entries(d), 1u);  // no temporary left behind
}

TEST(AtomicFile, FailureKeepsPreviousFileAndLeavesNoTemporary) {
  const fs::path d = temp_dir("fail");
  vst::write_text_atomically(d / "a.txt", "previous");
  EXPECT_THROW(vst::write_atomically(d / "a.txt",
                                     [](const fs::path& tmp) {
                                       std::ofstream(tmp) << "half";
                                       throw std::runtime_error("disk on fire");
                                     }),
               std::runtime_error);
  EXPECT_EQ(slurp(d / "a.txt"), "previous");
  EXPECT_EQ(entries(d), 1u);
}

TEST(AtomicFile, FailureWithoutPreviousLeavesNothing) {
  const fs::path d = temp_dir("none");
  EXPECT_THROW(vst::write_atomically(d / "b.txt", [](const fs::path&) { throw vst::Error(vst::ErrorCategory::Io, "x"); }),
               vst::Error);
  EXPECT_FALSE(fs::exists(d / "b.txt"));
  EXPECT_EQ(entries(d), 0u);
}

TEST(AtomicFile, RefusesToOverwriteAnInput) {
  const fs::path d = temp_dir("input");
  vst::write_text_atomically(d / "case.toml", "schema = 1");
  EXPECT_THROW(vst::refuse_overwrite_of_inputs(d / "case.toml", {d / "case.toml"}), vst::Error);
  EXPECT_NO_THROW(vst::refuse_overwrite_of_inputs(d / "mesh.h5", {d / "case.toml"}));
}

TEST(AtomicFile, StaleEntriesOfDeadProcessesAreRemoved) {
  // A killed run leaves temporaries and staging folders named after its pid; the next run
  // removes those whose process is gone and keeps a live process's.
  const fs::path d = temp_dir("stale");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // reaped: the pid names no process now
  const std::string dead = std::to_string(child), live = std::to_string(::getpid());
  fs::create_directories(d / (".vst-projection." + dead) / "images");
  std::ofstream(d / (".vst-projection." + dead) / "images" / "view.exr") << "partial";
  fs::create_directories(d / (".vst-projection." + live));
  std::ofstream(d / (".out.csv.tmp." + dead + ".0")) << "partial";
  std::ofstream(d / (".vst-projection." + dead + "x")) << "not a pid";  // not this pattern: kept
  vst::remove_stale_temporaries(d, ".vst-projection.");
  vst::remove_stale_temporaries(d, ".out.csv.tmp.");
  EXPECT_FALSE(fs::exists(d / (".vst-projection." + dead)));
  EXPECT_FALSE(fs::exists(d / (".out.csv.tmp." + dead + ".0")));
  EXPECT_TRUE(fs::exists(d / (".vst-projection." + live)));
  EXPECT_TRUE(fs::exists(d / (".vst-projection." + dead + "x")));
  fs::remove_all(d);
}
