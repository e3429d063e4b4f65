#include "projection/json.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace vst::projection {

Json& Json::set(const std::string& key, Json value) {
  auto* o = std::get_if<Object>(&v_);
  require(o != nullptr, "Json::set on a non-object");
  for (auto& [k, v] : *o)
    if (k == key) {
      v = std::move(value);
      return *this;
    }
  o->emplace_back(key, std::move(value));
  return *this;
}

Json& Json::push(Json value) {
  auto* a = std::get_if<Array>(&v_);
  require(a != nullptr, "Json::push on a non-array");
  a->push_back(std::move(value));
  return *this;
}

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

void Json::write(std::string& out, int indent) const {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' '), end_pad(static_cast<std::size_t>(indent), ' ');
  if (std::holds_alternative<std::nullptr_t>(v_)) {
    out += "null";
  } else if (const bool* b = std::get_if<bool>(&v_)) {
    out += *b ? "true" : "false";
  } else if (const double* d = std::get_if<double>(&v_)) {
    if (!std::isfinite(*d)) {
      out += "null";
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.9g", *d);  // 9 digits: below any figure we report
      out += buf;
    }
  } else if (const std::int64_t* i = std::get_if<std::int64_t>(&v_)) {
    out += std::to_string(*i);
  } else if (const std::string* s = std::get_if<std::string>(&v_)) {
    out += json_quote(*s);
  } else if (const Array* a = std::get_if<Array>(&v_)) {
    if (a->empty()) {
      out += "[]";
      return;
    }
    out += "[\n";
    for (std::size_t k = 0; k < a->size(); ++k) {
      out += pad;
      (*a)[k].write(out, indent + 2);
      out += k + 1 < a->size() ? ",\n" : "\n";
    }
    out += end_pad + "]";
  } else if (const Object* o = std::get_if<Object>(&v_)) {
    if (o->empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    for (std::size_t k = 0; k < o->size(); ++k) {
      out += pad + json_quote((*o)[k].first) + ": ";
      (*o)[k].second.write(out, indent + 2);
      out += k + 1 < o->size() ? ",\n" : "\n";
    }
    out += end_pad + "}";
  }
}

std::string Json::dump() const {
  std::string out;
  write(out, 0);
  return out + "\n";
}

}  // namespace vst::projection
