#include "solver/lights/ies_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/error.h"
#include "solver/lights/photometric_text.h"

namespace vst::lights {
namespace {

constexpr double kTol = 1e-6;  // degrees

std::string trim(const std::string& s) {
  std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

bool starts_with_ci(const std::string& s, const std::string& prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(s[i])) != std::toupper(static_cast<unsigned char>(prefix[i]))) return false;
  return true;
}

bool near(double a, double b) { return std::abs(a - b) < kTol; }

// Angles with the line each came from, checked to increase.
std::vector<double> read_angles(NumberStream& in, int count, const std::string& what, const std::filesystem::path& file,
                                std::vector<int>* lines) {
  std::vector<double> a;
  for (int i = 0; i < count; ++i) {
    a.push_back(in.next(what + " " + std::to_string(i + 1) + " of " + std::to_string(count)));
    lines->push_back(in.last_line());
    if (i > 0 && !(a[i] > a[i - 1]))
      photometric_error(file, in.last_line(),
                        what + "s must increase (" + std::to_string(a[i - 1]) + " then " + std::to_string(a[i]) +
                            "); wrong count in the header?");
  }
  return a;
}

TiltTable read_tilt(NumberStream& in, const std::filesystem::path& file) {
  TiltTable t;
  t.lamp_geometry = in.next_int("TILT lamp-to-luminaire geometry");
  if (t.lamp_geometry < 1 || t.lamp_geometry > 3)
    photometric_error(file, in.last_line(), "TILT lamp-to-luminaire geometry must be 1, 2 or 3");
  int n = in.next_int("number of TILT angles");
  if (n < 1) photometric_error(file, in.last_line(), "number of TILT angles must be >= 1");
  std::vector<int> lines;
  t.angles = read_angles(in, n, "TILT angle", file, &lines);
  for (int i = 0; i < n; ++i) {
    t.factors.push_back(in.next("TILT multiplying factor " + std::to_string(i + 1) + " of " + std::to_string(n)));
    if (t.factors.back() < 0) photometric_error(file, in.last_line(), "TILT multiplying factors must be >= 0");
  }
  return t;
}

}  // namespace

PhotometricData read_ies(const std::filesystem::path& file) { return parse_ies(read_text_file(file), file); }

PhotometricData parse_ies(const std::string& text, const std::filesystem::path& file) {
  const std::vector<TextLine> lines = split_lines(text);
  if (lines.empty()) photometric_error(file, 0, "empty IES file");
  const std::string first = trim(lines[0].text);
  int version = 1986;
  if (starts_with_ci(first, "IESNA:LM-63-2002") || starts_with_ci(first, "IES:LM-63-2019")) version = 2002;
  else if (starts_with_ci(first, "IESNA:LM-63-1995")) version = 1995;
  else if (starts_with_ci(first, "IESNA91")) version = 1991;

  // Header lines up to TILT=: keywords "[...]" after a version line; free text in 1986 files.
  std::size_t tilt_index = lines.size();
  for (std::size_t i = version == 1986 ? 0 : 1; i < lines.size(); ++i) {
    std::string l = trim(lines[i].text);
    if (starts_with_ci(l, "TILT=") || starts_with_ci(l, "TILT ")) {
      tilt_index = i;
      break;
    }
    if (version != 1986 && !l.empty() && l[0] != '[')
      photometric_error(file, lines[i].number, "expected a [KEYWORD] line or TILT=, found '" + l + "'");
  }
  if (tilt_index == lines.size())
    photometric_error(file, lines.back().number, "missing TILT= line (NONE, INCLUDE or a file name) before the data");
  std::string tilt_spec = trim(lines[tilt_index].text);
  std::size_t eq = tilt_spec.find('=');
  tilt_spec = trim(tilt_spec.substr((eq == std::string::npos ? tilt_spec.find(' ') : eq) + 1));

  NumberStream in(lines, tilt_index + 1, file);
  PhotometricData out{PhotometricWeb(PhotometricSystem::C, {0}, {0, 180}, {{0, 0}}, true), -1, std::nullopt, {}, file};
  out.format = version == 1986 ? "IES LM-63-1986" : first;
  if (starts_with_ci(tilt_spec, "INCLUDE")) {
    out.tilt = read_tilt(in, file);
  } else if (!starts_with_ci(tilt_spec, "NONE")) {
    if (tilt_spec.empty()) photometric_error(file, lines[tilt_index].number, "TILT= names nothing");
    std::filesystem::path tilt_file = file.parent_path() / tilt_spec;
    std::vector<TextLine> tilt_lines = split_lines(read_text_file(tilt_file));
    NumberStream tilt_in(tilt_lines, 0, tilt_file);
    out.tilt = read_tilt(tilt_in, tilt_file);
  }

  const int lamps = in.next_int("number of lamps");
  if (lamps < 1) photometric_error(file, in.last_line(), "number of lamps must be >= 1");
  const double lumens = in.next("lumens per lamp");
  const double multiplier = in.next("candela multiplier");
  if (multiplier < 0) photometric_error(file, in.last_line(), "candela multiplier must be >= 0");
  const int n_vertical = in.next_int("number of vertical angles");
  if (n_vertical < 1) photometric_error(file, in.last_line(), "number of vertical angles must be >= 1");
  const int n_horizontal = in.next_int("number of horizontal angles");
  if (n_horizontal < 1) photometric_error(file, in.last_line(), "number of horizontal angles must be >= 1");
  const int type = in.next_int("photometric type");
  const int type_line = in.last_line();
  if (type < 1 || type > 3) photometric_error(file, type_line, "photometric type must be 1 (C), 2 (B) or 3 (A)");
  const int units = in.next_int("units type");
  if (units != 1 && units != 2) photometric_error(file, in.last_line(), "units type must be 1 (feet) or 2 (metres)");
  for (const char* what : {"luminous width", "luminous length", "luminous height"}) in.next(what);
  const double ballast = in.next("ballast factor");
  const double second = in.next(version >= 2002 ? "future use value" : "ballast-lamp photometric factor");
  in.next("input watts");
  if (ballast < 0 || second < 0) photometric_error(file, in.last_line(), "ballast factors must be >= 0");

  std::vector<int> v_lines, h_lines;
  std::vector<double> vertical = read_angles(in, n_vertical, "vertical angle", file, &v_lines);
  std::vector<double> horizontal = read_angles(in, n_horizontal, "horizontal angle", file, &h_lines);
  std::vector<std::vector<double>> cd(static_cast<std::size_t>(n_horizontal));
  for (int h = 0; h < n_horizontal; ++h)
    for (int v = 0; v < n_vertical; ++v) {
      double c = in.next("candela value " + std::to_string(h * n_vertical + v + 1) + " of " +
                         std::to_string(n_horizontal * n_vertical) + " (truncated data)");
      if (c < 0) photometric_error(file, in.last_line(), "candela values must be >= 0");
      cd[static_cast<std::size_t>(h)].push_back(c);
    }
  if (!in.at_end())
    photometric_error(file, in.line(),
                      "wrong counts: numbers continue after the " + std::to_string(n_horizontal) + " x " +
                          std::to_string(n_vertical) + " candela values given in the header");

  const double scale = multiplier * ballast * (version >= 2002 ? 1.0 : second);
  for (auto& row : cd)
    for (double& c : row) c *= scale;
  out.rated_flux = lumens < 0 ? -1.0 : lamps * lumens * scale;

  if (type == 1) {
    // Type C: planes = horizontal angles, polar = vertical angles (gamma from nadir).
    if (n_vertical < 2) photometric_error(file, v_lines[0], "type C needs at least two vertical angles");
    if (vertical.front() < -kTol || vertical.back() > 180 + kTol)
      photometric_error(file, v_lines.back(), "type C vertical angles must lie in 0..180");
    const double f = horizontal.front(), l = horizontal.back();
    bool periodic = true;
    if (n_horizontal == 1) {
      horizontal = {0.0};
    } else if (near(f, 0) && near(l, 90)) {
      mirror_planes(horizontal, cd, 90, true);
      mirror_planes(horizontal, cd, 180, true);
    } else if (near(f, 0) && near(l, 180)) {
      mirror_planes(horizontal, cd, 180, true);
    } else if (near(f, 90) && near(l, 270)) {
      mirror_planes(horizontal, cd, 90, true);
    } else if (near(f, 0) && l > 180 && l <= 360 + kTol) {
      if (near(l, 360)) {  // C360 repeats C0
        horizontal.pop_back();
        cd.pop_back();
      }
    } else {
      photometric_error(file, h_lines.back(),
                        "type C horizontal angles " + std::to_string(f) + ".." + std::to_string(l) +
                            " fit no LM-63 lateral symmetry (0, 0-90, 0-180, 90-270, 0-360)");
    }
    out.web = PhotometricWeb(PhotometricSystem::C, horizontal, vertical, cd, periodic);
  } else {
    // Types A and B: planes = vertical angles V, polar theta = 90 + H (horizontal angles).
    if (n_vertical < 2 || n_horizontal < 2)
      photometric_error(file, type_line, "types A and B need at least two vertical and two horizontal angles");
    if (horizontal.front() < -90 - kTol || horizontal.back() > 90 + kTol)
      photometric_error(file, h_lines.back(), "type A/B horizontal angles must lie in -90..90");
    if (vertical.front() < -180 - kTol || vertical.back() > 180 + kTol)
      photometric_error(file, v_lines.back(), "type A/B vertical angles must lie in -180..180");
    std::vector<double> polars;
    for (double h : horizontal) polars.push_back(90.0 + h);
    std::vector<std::vector<double>> table(static_cast<std::size_t>(n_vertical),
                                           std::vector<double>(static_cast<std::size_t>(n_horizontal)));
    for (int h = 0; h < n_horizontal; ++h)
      for (int v = 0; v < n_vertical; ++v)
        table[static_cast<std::size_t>(v)][static_cast<std::size_t>(h)] =
            cd[static_cast<std::size_t>(h)][static_cast<std::size_t>(v)];
    if (near(horizontal.front(), 0)) mirror_polars(polars, table);  // laterally symmetric
    if (near(vertical.front(), 0)) mirror_planes(vertical, table, 0, false);
    bool periodic = vertical.back() - vertical.front() >= 360 - kTol;
    if (periodic) {
      vertical.pop_back();
      table.pop_back();
    }
    out.web = PhotometricWeb(type == 2 ? PhotometricSystem::B : PhotometricSystem::A, vertical, polars, table, periodic);
  }
  return out;
}

}  // namespace vst::lights
