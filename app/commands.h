#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vst::app {

struct Options {
  std::filesystem::path case_file, output_dir;
  int threads = 0;
  std::string log_level = "info";
  std::vector<std::string> overrides;
  bool overwrite = false, quiet = false;
  std::string camera, until;
  double frame = -1;
  std::vector<std::string> names;  // validate: comparisons to run
  std::filesystem::path manifest;
};

int cmd_check(const Options& o);
int cmd_mesh(const Options& o);
int cmd_solve(const Options& o);
int cmd_run(const Options& o);
int cmd_project(const Options& o);
int cmd_validate(const Options& o);
int cmd_optics(const Options& o);
// A subcommand whose stage does not exist yet: says so, exits non-zero.

}  // namespace vst::app
