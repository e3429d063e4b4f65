#pragma once
// Internal to the .smv reader: the file as numbered lines, with a cursor, and the number
// parsing every keyword's data lines need. Failures are vst::Error(InputFile, file + line).
#include <string>
#include <vector>

#include "core/error.h"

namespace vst::mesh::fds::detail {

class SmvLines {
public:
  explicit SmvLines(std::string path);  // reads the whole file (text, small)

  const std::string& path() const { return path_; }
  bool at_end() const { return pos_ >= lines_.size(); }
  int line_number() const { return int(pos_); }  // 1-based number of the line last taken
  const std::string& peek() const { return lines_[pos_]; }
  // The next line; fails naming `what` if the file ends first.
  const std::string& next(const std::string& what);

  [[noreturn]] void fail(const std::string& message) const { fail_at(message, line_number()); }
  [[noreturn]] void fail_at(const std::string& message, int line) const {
    throw Error(ErrorCategory::InputFile, message, {path_, line});
  }

private:
  std::string path_;
  std::vector<std::string> lines_;
  std::size_t pos_ = 0;
};

// Whitespace-separated tokens of `text` (the part before any '!', unless keep_comment).
std::vector<std::string> tokens(const std::string& text);
// The part of a line before '!' and the trimmed part after it ("" when there is no '!').
std::string before_comment(const std::string& line);
std::string after_comment(const std::string& line);
std::string trim(const std::string& s);

// Parses a token as a finite double / an int, failing at the cursor's line with `what`.
double to_double(const SmvLines& in, const std::string& token, const std::string& what);
int to_int(const SmvLines& in, const std::string& token, const std::string& what);

// The next line's numbers before any '!': at least `min_count` of them, all finite.
std::vector<double> numbers(SmvLines& in, std::size_t min_count, const std::string& what);

}  // namespace vst::mesh::fds::detail
