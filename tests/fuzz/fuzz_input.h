#pragma once
// Shared by the libFuzzer targets (tests/fuzz/*_fuzz.cpp): the input as text or as a file, and
// the one rule every reader must keep — a bad input ends in vst::Error, nothing else. Any other
// exception (std::bad_alloc from a length field taken on trust, std::out_of_range, ...), a
// crash, a hang or a sanitizer report is a bug the fuzzer reports.
#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "core/error.h"

namespace vst::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Writes the input to a temporary file with the given extension (readers that take paths, and
// readers that pick the format by extension). The file lies in a folder of this process made
// by mkdtemp, so its path has the same length in every run: error messages that echo the path
// then cover the same code on every machine, which keeps `.ci/fuzz ci` (fixed seed, fixed
// executions) on one path through the inputs (a pid in the name made the runs diverge).
inline std::filesystem::path as_file(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  struct Folder {
    std::filesystem::path path;
    Folder() {
      std::string pattern = (std::filesystem::temp_directory_path() / "vst_fuzz_XXXXXX").string();
      if (!::mkdtemp(pattern.data())) std::abort();
      path = pattern;
    }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder folder;
  const std::filesystem::path p = folder.path / ("input" + extension);
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return p;
}

template <class F>
int expect_vst_errors_only(F&& read) {
  try {
    read();
  } catch (const vst::Error&) {
    // The reader refused the input with a located error: the expected outcome for garbage.
  }
  return 0;
}

}  // namespace vst::fuzz
