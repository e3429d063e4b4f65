#include "mesh/fds/smv_lines.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace vst::mesh::fds::detail {

SmvLines::SmvLines(std::string path) : path_(std::move(path)) {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw Error(ErrorCategory::InputFile, "cannot open the Smokeview file", {path_});
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files from Windows runs
    lines_.push_back(std::move(line));
  }
}

const std::string& SmvLines::next(const std::string& what) {
  if (pos_ >= lines_.size()) fail_at("file ends where " + what + " should follow", int(lines_.size()));
  return lines_[pos_++];
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string before_comment(const std::string& line) { return line.substr(0, line.find('!')); }

std::string after_comment(const std::string& line) {
  const auto p = line.find('!');
  return p == std::string::npos ? std::string() : trim(line.substr(p + 1));
}

std::vector<std::string> tokens(const std::string& text) {
  std::istringstream s(text);
  std::vector<std::string> out;
  std::string t;
  while (s >> t) out.push_back(t);
  return out;
}

double to_double(const SmvLines& in, const std::string& token, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    in.fail("'" + token + "' is not a number in " + what);
  return v;
}

int to_int(const SmvLines& in, const std::string& token, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(token.c_str(), &end, 10);
  if (end == token.c_str() || *end != '\0' || errno == ERANGE || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max())
    in.fail("'" + token + "' is not an integer in " + what);
  return int(v);
}

std::vector<double> numbers(SmvLines& in, std::size_t min_count, const std::string& what) {
  const auto t = tokens(before_comment(in.next(what)));
  if (t.size() < min_count)
    in.fail(what + " has " + std::to_string(t.size()) + " numbers, expected at least " + std::to_string(min_count));
  std::vector<double> v;
  for (const auto& s : t) v.push_back(to_double(in, s, what));
  return v;
}

}  // namespace vst::mesh::fds::detail
