#include "mesh/fds/fortran_file.h"

#include <cmath>
#include <cstring>
#include <filesystem>

namespace vst::mesh::fds {

std::int32_t le_int32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  const std::uint32_t v =
      std::uint32_t(u[0]) | (std::uint32_t(u[1]) << 8) | (std::uint32_t(u[2]) << 16) | (std::uint32_t(u[3]) << 24);
  std::int32_t out;
  std::memcpy(&out, &v, 4);
  return out;
}

float le_float32(const char* p) {
  const std::int32_t bits = le_int32(p);
  float out;
  std::memcpy(&out, &bits, 4);
  return out;
}

FortranFile::FortranFile(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  const auto sz = std::filesystem::file_size(path_, ec);
  if (ec) throw Error(ErrorCategory::InputFile, "cannot open FDS output file: " + ec.message(), {path_});
  in_.open(path_, std::ios::binary);
  if (!in_) throw Error(ErrorCategory::InputFile, "cannot open FDS output file", {path_});
  size_ = std::int64_t(sz);
}

void FortranFile::fail(const std::string& message, std::int64_t offset) const {
  throw Error(ErrorCategory::InputFile, message, SourceLocation::at_byte(path_, offset));
}

std::int32_t FortranFile::read_marker(std::int64_t at, const char* what) {
  if (at + 4 > size_) fail(std::string("file ends inside the record marker of the ") + what + " (truncated file?)", at);
  char buf[4];
  in_.seekg(at);
  if (!in_.read(buf, 4)) fail(std::string("cannot read the record marker of the ") + what, at);
  return le_int32(buf);
}

Record FortranFile::read(const char* what) {
  Record r;
  r.offset = pos_;
  if (pos_ >= size_) fail(std::string("file ends where the ") + what + " should start (truncated file?)", pos_);
  const std::int32_t n = read_marker(pos_, what);
  // Bound the length by what is left before allocating: a corrupt marker must fail here.
  if (n < 0 || std::int64_t(n) > size_ - pos_ - 8)
    fail(std::string("record length ") + std::to_string(n) + " of the " + what + " does not fit in the " +
             std::to_string(size_ - pos_) + " bytes left (corrupt or truncated file)",
         pos_);
  r.bytes.resize(std::size_t(n));
  if (n > 0 && !in_.read(r.bytes.data(), n)) fail(std::string("cannot read the ") + what, pos_ + 4);
  const std::int32_t tail = read_marker(pos_ + 4 + n, what);
  if (tail != n)
    fail(std::string("trailing record marker ") + std::to_string(tail) + " of the " + what +
             " disagrees with the leading one " + std::to_string(n),
         pos_ + 4 + n);
  pos_ += 8 + std::int64_t(n);
  return r;
}

Record FortranFile::read_exact(std::size_t n, const char* what) {
  const std::int64_t at = pos_;
  if (pos_ < size_) {
    // Check the leading marker before reading, so a wrong length never allocates.
    const std::int32_t len = read_marker(pos_, what);
    if (std::int64_t(len) != std::int64_t(n))
      fail(std::string("the ") + what + " has " + std::to_string(len) + " bytes, expected " + std::to_string(n), at);
  }
  return read(what);
}

void FortranFile::skip_exact(std::size_t n, const char* what) {
  const std::int64_t at = pos_;
  if (pos_ >= size_) fail(std::string("file ends where the ") + what + " should start (truncated file?)", pos_);
  const std::int32_t len = read_marker(pos_, what);
  if (std::int64_t(len) != std::int64_t(n))
    fail(std::string("the ") + what + " has " + std::to_string(len) + " bytes, expected " + std::to_string(n), at);
  if (std::int64_t(n) > size_ - pos_ - 8) fail(std::string("the ") + what + " is cut short (truncated file)", at);
  const std::int32_t tail = read_marker(pos_ + 4 + std::int64_t(n), what);
  if (tail != len)
    fail(std::string("trailing record marker ") + std::to_string(tail) + " of the " + what +
             " disagrees with the leading one " + std::to_string(len),
         pos_ + 4 + std::int64_t(n));
  pos_ += 8 + std::int64_t(n);
}

std::vector<std::int32_t> FortranFile::read_ints(std::size_t count, const char* what) {
  const Record r = read_exact(count * 4, what);
  std::vector<std::int32_t> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = le_int32(r.bytes.data() + 4 * i);
  return out;
}

std::vector<float> FortranFile::read_floats(std::size_t count, const char* what) {
  const Record r = read_exact(count * 4, what);
  std::vector<float> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    out[i] = le_float32(r.bytes.data() + 4 * i);
    if (!std::isfinite(out[i]))
      fail(std::string("non-finite value (NaN or Inf) in the ") + what + ", element " + std::to_string(i),
           r.payload_offset() + std::int64_t(4 * i));
  }
  return out;
}

std::string FortranFile::read_string(std::size_t length, const char* what) {
  const Record r = read_exact(length, what);
  std::string s(r.bytes.begin(), r.bytes.end());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 32 || c > 126)
      fail(std::string("the ") + what + " is not printable ASCII", r.payload_offset() + std::int64_t(i));
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace vst::mesh::fds
