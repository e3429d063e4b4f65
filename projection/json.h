#pragma once
// A minimal JSON value for metrics.json: objects keep their insertion order (stable, diffable
// files); non-finite numbers are written as null (JSON has no NaN or infinity).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace vst::projection {

class Json {
public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() : v_(nullptr) {}
  Json(std::nullptr_t) : v_(nullptr) {}
  Json(bool b) : v_(b) {}
  Json(double d) : v_(d) {}
  Json(int i) : v_(static_cast<double>(i)) {}
  Json(std::int64_t i) : v_(i) {}
  Json(std::uint64_t i) : v_(static_cast<std::int64_t>(i)) {}
  Json(const char* s) : v_(std::string(s)) {}
  Json(std::string s) : v_(std::move(s)) {}
  Json(Array a) : v_(std::move(a)) {}

  static Json object() {
    Json j;
    j.v_ = Object{};
    return j;
  }
  static Json array() {
    Json j;
    j.v_ = Array{};
    return j;
  }

  // Object: appends (or replaces) key; returns *this for chaining.
  Json& set(const std::string& key, Json value);
  // Array: appends.
  Json& push(Json value);

  // Serialised with two-space indentation.
  std::string dump() const;

  // Reading back (json_parse.cpp: merging into an earlier metrics.json). nullptr / nullopt
  // where the value is not of that kind.
  const Json* find(const std::string& key) const;  // an object's member
  const Array* items() const;                      // an array's elements
  const std::string* text() const;                 // a string
  std::optional<double> number() const;            // a number (integer or not)
  std::optional<std::int64_t> integer() const;     // a number with no fraction or exponent
  bool is_null() const { return std::holds_alternative<std::nullptr_t>(v_); }

private:
  void write(std::string& out, int indent) const;
  std::variant<std::nullptr_t, bool, double, std::int64_t, std::string, Array, Object> v_;
};

// Parses a JSON text (RFC 8259; numbers without fraction or exponent become integers, so
// dump() writes a parsed file back as it was). Throws vst::Error(InputFile) naming `file` and
// the byte offset where the text stops being JSON.
Json parse_json(const std::string& text, const std::string& file);

// JSON string escaping (quotes included).
std::string json_quote(const std::string& s);

}  // namespace vst::projection
