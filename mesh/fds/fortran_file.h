#pragma once
// Reader for Fortran "unformatted sequential" files as FDS writes them (little-endian,
// ../shared/fds/README.md, "Real FDS output"): every record is
//
// | bytes | type    | meaning                                    |
// |-------|---------|--------------------------------------------|
// | 4     | int32   | payload length n                           |
// | n     | bytes   | payload                                    |
// | 4     | int32   | payload length again (must equal the first)|
//
// The reader streams the file and never trusts a length before it has checked it against
// the bytes that are left, so a corrupt marker cannot make it allocate more than the file
// holds. Every failure is vst::Error(InputFile) with the file name and the byte offset of
// the record (or value) that is wrong.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"

namespace vst::mesh::fds {

// One record's payload and where it started (offset of its leading marker).
struct Record {
  std::vector<char> bytes;
  std::int64_t offset = 0;
  std::int64_t payload_offset() const { return offset + 4; }
};

class FortranFile {
public:
  explicit FortranFile(std::string path);  // throws InputFile if it cannot be opened

  const std::string& path() const { return path_; }
  std::int64_t size() const { return size_; }
  std::int64_t position() const { return pos_; }
  bool at_end() const { return pos_ == size_; }

  // The next record; `what` names it in messages ("slice time record").
  Record read(const char* what);
  // The next record, which must hold exactly `n` bytes.
  Record read_exact(std::size_t n, const char* what);
  // Skips the next record, which must hold exactly `n` bytes (checks both markers).
  void skip_exact(std::size_t n, const char* what);

  // Typed views of records with an exact element count.
  std::vector<std::int32_t> read_ints(std::size_t count, const char* what);
  // Floats, each checked finite (a NaN or Inf names its own byte offset).
  std::vector<float> read_floats(std::size_t count, const char* what);
  // A blank-padded fixed-length string, trailing blanks removed.
  std::string read_string(std::size_t length, const char* what);

  [[noreturn]] void fail(const std::string& message, std::int64_t offset) const;

private:
  std::int32_t read_marker(std::int64_t at, const char* what);
  std::string path_;
  std::ifstream in_;
  std::int64_t size_ = 0;
  std::int64_t pos_ = 0;
};

// Little-endian decoding of payload bytes (FDS output is little-endian on every platform
// FDS ships for; the README states it for these files).
std::int32_t le_int32(const char* p);
float le_float32(const char* p);

}  // namespace vst::mesh::fds
