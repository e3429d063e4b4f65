// VENT IDs from the FDS input file: the .smv lists vents by ordinal only, and the ordinal is
// the input order of the &VENT lines (FDS read.f90 READ_VENT), so the k-th &VENT gives the
// ID of ordinal k. A namelist group runs from "&VENT" to the next "/" outside quotes.
#include <fstream>
#include <sstream>

#include "mesh/fds/smv_sections.h"

namespace vst::mesh::fds::detail {
namespace {

std::string upper(std::string s) {
  for (auto& ch : s) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

// The value of KEY='...' in a namelist group body, or "" (keys compared in upper case).
std::string quoted_value(const std::string& body, const std::string& key) {
  const std::string up = upper(body);
  for (std::size_t p = up.find(key); p != std::string::npos; p = up.find(key, p + 1)) {
    if (p > 0 && (std::isalnum(static_cast<unsigned char>(up[p - 1])) || up[p - 1] == '_')) continue;
    std::size_t q = p + key.size();
    while (q < up.size() && up[q] == ' ') ++q;
    if (q >= up.size() || up[q] != '=') continue;
    ++q;
    while (q < up.size() && up[q] == ' ') ++q;
    if (q >= up.size() || (up[q] != '\'' && up[q] != '"')) return {};
    const char quote = body[q];
    const auto end = body.find(quote, q + 1);
    if (end == std::string::npos) return {};
    return body.substr(q + 1, end - q - 1);
  }
  return {};
}

}  // namespace

std::vector<std::string> read_vent_ids(const std::string& fds_path) {
  std::ifstream in(fds_path);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<std::string> ids;
  for (std::size_t p = 0; (p = text.find('&', p)) != std::string::npos; ++p) {
    if (upper(text.substr(p, 5)) != "&VENT") continue;
    // The group body: up to the first '/' outside quotes.
    std::size_t e = p + 5;
    char quote = 0;
    for (; e < text.size(); ++e) {
      if (quote) {
        if (text[e] == quote) quote = 0;
      } else if (text[e] == '\'' || text[e] == '"') quote = text[e];
      else if (text[e] == '/') break;
    }
    const std::string body = text.substr(p + 5, e - p - 5);
    if (!quoted_value(body, "MULT_ID").empty()) return {};  // ordinals no longer follow the lines
    ids.push_back(quoted_value(body, "ID"));
    p = e;
  }
  return ids;
}

}  // namespace vst::mesh::fds::detail
