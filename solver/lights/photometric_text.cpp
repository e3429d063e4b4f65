#include "solver/lights/photometric_text.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace vst::lights {

void photometric_error(const std::filesystem::path& file, int line, const std::string& message) {
  throw Error(ErrorCategory::InputFile, message, SourceLocation{file.string(), line, 0, {}});
}

std::vector<TextLine> split_lines(const std::string& text) {
  std::vector<TextLine> lines;
  std::string current;
  int number = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '\r' || c == '\n') {
      lines.push_back({number++, current});
      current.clear();
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
    } else {
      current += c;
    }
  }
  if (!current.empty()) lines.push_back({number, current});
  return lines;
}

std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(ErrorCategory::InputFile, "cannot open photometric file", SourceLocation{file.string(), 0, 0, {}});
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

NumberStream::NumberStream(const std::vector<TextLine>& lines, std::size_t first_line, std::filesystem::path file,
                           bool decimal_comma)
    : lines_(&lines), line_index_(first_line), file_(std::move(file)), decimal_comma_(decimal_comma) {}

void NumberStream::fill() {
  while (token_index_ >= tokens_.size() && line_index_ < lines_->size()) {
    const TextLine& l = (*lines_)[line_index_++];
    std::istringstream s(l.text);
    tokens_.clear();
    token_index_ = 0;
    for (std::string t; s >> t;) tokens_.push_back(t);
    token_line_ = l.number;
  }
}

bool NumberStream::at_end() {
  fill();
  return token_index_ >= tokens_.size();
}

int NumberStream::line() const {
  if (token_index_ < tokens_.size()) return token_line_;
  return lines_->empty() ? 0 : lines_->back().number;
}

int NumberStream::last_line() const { return last_line_; }

double NumberStream::next(const std::string& what) {
  fill();
  if (token_index_ >= tokens_.size())
    photometric_error(file_, lines_->empty() ? 0 : lines_->back().number,
                      "truncated data: file ends where " + what + " was expected");
  std::string token = tokens_[token_index_++];
  last_line_ = token_line_;
  if (decimal_comma_) std::replace(token.begin(), token.end(), ',', '.');
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    photometric_error(file_, last_line_, "expected a number for " + what + ", found '" + token + "'");
  return v;
}

int NumberStream::next_int(const std::string& what) {
  double v = next(what);
  if (v != std::floor(v) || std::abs(v) > 1e9) photometric_error(file_, last_line_, what + " must be an integer");
  return static_cast<int>(v);
}

}  // namespace vst::lights
