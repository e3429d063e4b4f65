#include "core/stage_key.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/case.h"
#include "core/case_reader.h"
#include "core/error.h"

namespace vst {

namespace detail {

namespace {

// Numbers in their shortest round-trip form, integers and whole floats alike ("100" for 100
// and 100.0), so that only a change of value changes a key, never one of spelling.
std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

std::string value_text(const toml::node& n) {
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + value_text(*a->get(i));
    return out + "]";
  }
  if (const auto* t = n.as_table()) {  // an inline table inside an array of values
    std::string out = "{";
    bool first = true;
    for (const auto& [k, v] : *t) {
      out += (first ? "" : ", ") + std::string(k.str()) + " = " + value_text(v);
      first = false;
    }
    return out + "}";
  }
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return number_text(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* s = n.as_string()) return quoted(s->get());
  std::ostringstream o;  // dates and times: as TOML writes them
  n.visit([&](const auto& v) { o << v; });
  return o.str();
}

void flatten(const toml::table& t, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      flatten(*sub, key + ".", out);
    } else if (const auto* a = v.as_array(); a && a->is_array_of_tables() && !a->empty()) {
      // [[material]] etc.: by position, so that two tables never share a key.
      for (std::size_t i = 0; i < a->size(); ++i) flatten(*a->get(i)->as_table(), key + "." + std::to_string(i) + ".", out);
    } else {
      out[key] = value_text(v);
    }
  }
}

}  // namespace

std::map<std::string, std::string> stated_keys(const toml::table& root) {
  std::map<std::string, std::string> out;
  flatten(root, "", out);
  return out;
}

}  // namespace detail

namespace {

std::vector<std::string> components(const std::string& key) {
  std::vector<std::string> out;
  std::istringstream in(key);
  for (std::string part; std::getline(in, part, '.');) out.push_back(part);
  return out;
}

// `key` is `pattern` or lies under it; "*" in the pattern stands for any one component.
bool under(const std::vector<std::string>& key, const std::vector<std::string>& pattern) {
  if (pattern.size() > key.size()) return false;
  for (std::size_t i = 0; i < pattern.size(); ++i)
    if (pattern[i] != "*" && pattern[i] != key[i]) return false;
  return true;
}

}  // namespace

StageKey stated_keys(const Case& c, const std::vector<std::string>& left_out) {
  std::vector<std::vector<std::string>> patterns;
  for (const std::string& l : left_out) patterns.push_back(components(l));
  StageKey out;
  for (const auto& [k, v] : c.stated) {
    const std::vector<std::string> key = components(k);
    if (std::none_of(patterns.begin(), patterns.end(), [&](const auto& p) { return under(key, p); })) out[k] = v;
  }
  return out;
}

std::string to_text(const StageKey& key) {
  std::string out;
  for (const auto& [k, v] : key) out += k + " = " + v + "\n";
  return out;
}

StageKey parse_stage_key(const std::string& text) {
  StageKey out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find(" = ");
    if (eq == std::string::npos)
      out[line] = "";
    else
      out[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return out;
}

std::string describe_differences(const StageKey& before, const StageKey& now, std::size_t max) {
  // A long array value would drown the message: shown cut.
  auto shown = [](const std::string& v) { return v.size() > 40 ? v.substr(0, 37) + "..." : v; };
  std::vector<std::string> items;
  for (const auto& [k, v] : now) {
    const auto it = before.find(k);
    if (it == before.end())
      items.push_back(k + " (not set before, " + shown(v) + " now)");
    else if (it->second != v)
      items.push_back(k + " (" + shown(it->second) + " before, " + shown(v) + " now)");
  }
  for (const auto& [k, v] : before)
    if (!now.contains(k)) items.push_back(k + " (" + shown(v) + " before, not set now)");
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < max; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > max) out += " and " + std::to_string(items.size() - max) + " more";
  return out;
}

std::string file_hash(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw Error(ErrorCategory::InputFile, "cannot read", {p.string()});
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a offset basis
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= std::uint8_t(buf[i]);
      h *= 1099511628211ull;  // FNV prime
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace vst
