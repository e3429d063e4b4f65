// parse_json and the Json readers (json.h): enough JSON to read back what Json::dump()
// writes, and to refuse, with the byte offset, anything that is not JSON.
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "projection/json.h"

namespace vst::projection {

const Json* Json::find(const std::string& key) const {
  if (const Object* o = std::get_if<Object>(&v_))
    for (const auto& [k, v] : *o)
      if (k == key) return &v;
  return nullptr;
}

const Json::Array* Json::items() const { return std::get_if<Array>(&v_); }
const std::string* Json::text() const { return std::get_if<std::string>(&v_); }

std::optional<double> Json::number() const {
  if (const double* d = std::get_if<double>(&v_)) return *d;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v_)) return double(*i);
  return std::nullopt;
}

std::optional<std::int64_t> Json::integer() const {
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v_)) return *i;
  return std::nullopt;
}

namespace {

class Parser {
public:
  Parser(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  Json document() {
    Json v = value(0);
    skip_space();
    if (pos_ != s_.size()) fail("text after the JSON value");
    return v;
  }

private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ErrorCategory::InputFile, "not valid JSON: " + what, SourceLocation::at_byte(file_, std::int64_t(pos_)));
  }
  void skip_space() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\n' || s_[pos_] == '\r' || s_[pos_] == '\t')) ++pos_;
  }
  bool take(char c) {
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!take(c)) fail(std::string("expected '") + c + "'");
  }
  bool word(const char* w) {
    const std::string t(w);
    if (s_.compare(pos_, t.size(), t) != 0) return false;
    pos_ += t.size();
    return true;
  }

  Json value(int depth) {
    if (depth > 64) fail("nested deeper than 64 levels");
    skip_space();
    if (pos_ >= s_.size()) fail("unexpected end");
    const char c = s_[pos_];
    if (c == '{') return object(depth);
    if (c == '[') return array(depth);
    if (c == '"') return Json(string());
    if (word("null")) return Json();
    if (word("true")) return Json(true);
    if (word("false")) return Json(false);
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    fail("unexpected character");
  }

  Json object(int depth) {
    ++pos_;
    Json o = Json::object();
    if (take('}')) return o;
    do {
      skip_space();
      if (pos_ >= s_.size() || s_[pos_] != '"') fail("expected a member name");
      const std::string key = string();
      expect(':');
      o.set(key, value(depth + 1));
    } while (take(','));
    expect('}');
    return o;
  }

  Json array(int depth) {
    ++pos_;
    Json a = Json::array();
    if (take(']')) return a;
    do a.push(value(depth + 1));
    while (take(','));
    expect(']');
    return a;
  }

  std::string string() {
    ++pos_;  // the opening quote
    std::string out;
    while (true) {
      if (pos_ >= s_.size()) fail("unterminated string");
      const unsigned char c = static_cast<unsigned char>(s_[pos_++]);
      if (c == '"') return out;
      if (c < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += char(c);
        continue;
      }
      if (pos_ >= s_.size()) fail("unterminated string");
      switch (s_[pos_++]) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': out += utf8(hex4()); break;
        default: fail("unknown escape");
      }
    }
  }
  unsigned hex4() {
    if (pos_ + 4 > s_.size()) fail("short \\u escape");
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = s_[pos_++];
      v = v * 16 +
          unsigned(h >= '0' && h <= '9'       ? h - '0'
                       : h >= 'a' && h <= 'f' ? h - 'a' + 10
                       : h >= 'A' && h <= 'F' ? h - 'A' + 10
                                              : (fail("bad \\u escape"), 0));
    }
    return v;
  }
  static std::string utf8(unsigned cp) {  // one UTF-16 unit, as metrics.json writes them (< 0x20)
    std::string o;
    if (cp < 0x80) {
      o += char(cp);
    } else if (cp < 0x800) {
      o += char(0xC0 | (cp >> 6));
      o += char(0x80 | (cp & 0x3F));
    } else {
      o += char(0xE0 | (cp >> 12));
      o += char(0x80 | ((cp >> 6) & 0x3F));
      o += char(0x80 | (cp & 0x3F));
    }
    return o;
  }

  Json number() {
    const std::size_t start = pos_;
    if (s_[pos_] == '-') ++pos_;
    auto digits = [&] {
      const std::size_t d = pos_;
      while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
      if (pos_ == d) fail("expected a digit");
    };
    digits();
    bool integral = true;
    if (pos_ < s_.size() && s_[pos_] == '.') {
      ++pos_;
      digits();
      integral = false;
    }
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      digits();
      integral = false;
    }
    const std::string t = s_.substr(start, pos_ - start);
    if (integral) {
      errno = 0;
      const long long i = std::strtoll(t.c_str(), nullptr, 10);
      if (errno == 0) return Json(std::int64_t(i));
    }
    const double d = std::strtod(t.c_str(), nullptr);
    if (!std::isfinite(d)) fail("number out of range");
    return Json(d);
  }

  const std::string& s_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

}  // namespace

Json parse_json(const std::string& text, const std::string& file) { return Parser(text, file).document(); }

}  // namespace vst::projection
