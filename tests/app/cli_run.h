#pragma once
// Running the built `vst` binary from a test (VST_BINARY, set by tests/CMakeLists.txt) and a
// fresh scratch folder per test: shared by the CLI tests.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace vst::testing {

struct CliRun {
  int status;
  std::string output;  // stdout + stderr
};

// dir: where it runs (relative paths on the command line resolve against it); "": here.
inline CliRun run_vst(const std::string& args, const std::filesystem::path& dir = {}) {
  const std::string cd = dir.empty() ? std::string() : "cd '" + dir.string() + "' && ";
  const std::string cmd = cd + std::string(VST_BINARY) + " " + args + " 2>&1";
  CliRun r{0, {}};
  FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
  return r;
}

// An empty folder <tmp>/<prefix>_<name>_<pid> (removed first if a killed run left it).
inline std::filesystem::path temp_dir(const std::string& prefix, const std::string& name) {
  std::filesystem::path d = std::filesystem::temp_directory_path() / (prefix + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace vst::testing
