#pragma once
// Shared by the libFuzzer targets (tests/fuzz/*_fuzz.cpp): the input as text or as a file, and
// the one rule every reader must keep — a bad input ends in vst::Error, nothing else. Any other
// exception (std::bad_alloc from a length field taken on trust, std::out_of_range, ...), a
// crash, a hang or a sanitizer report is a bug the fuzzer reports.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "mesh/error.h"

namespace vst::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Writes the input to a per-process temporary file with the given extension (readers that
// take paths, and readers that pick the format by extension).
inline std::filesystem::path as_file(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("vst_fuzz_" + std::to_string(::getpid()) + extension);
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
