#include "solver/lights/eulumdat_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "solver/lights/photometric_text.h"

namespace vst::lights {
namespace {

constexpr double kTol = 1e-6;  // degrees

bool near(double a, double b) { return std::abs(a - b) < kTol; }

class LdtLines {
public:
  LdtLines(const std::vector<TextLine>& lines, const std::filesystem::path& file) : lines_(lines), file_(file) {}

  const TextLine& at(std::size_t index, const std::string& what) const {
    if (index >= lines_.size())
      photometric_error(
          file_, lines_.empty() ? 0 : lines_.back().number,
          "truncated EULUMDAT file: ends where " + what + " (line " + std::to_string(index + 1) + ") was expected");
    return lines_[index];
  }

  double number(std::size_t index, const std::string& what) const {
    const TextLine& l = at(index, what);
    std::string t = l.text;
    std::replace(t.begin(), t.end(), ',', '.');
    errno = 0;
    char* end = nullptr;
    double v = std::strtod(t.c_str(), &end);
    while (end && (*end == ' ' || *end == '\t')) ++end;
    if (end == t.c_str() || (end && *end != '\0') || errno == ERANGE || !std::isfinite(v))
      photometric_error(file_, l.number, "expected a number for " + what + ", found '" + l.text + "'");
    return v;
  }

  int integer(std::size_t index, const std::string& what) const {
    double v = number(index, what);
    if (v != std::floor(v)) photometric_error(file_, at(index, what).number, what + " must be an integer");
    // Counts and flags are small; a value beyond int (fuzzing found 5e118) is a damaged file,
    // and converting it would be undefined behaviour.
    if (std::abs(v) > 1e9) photometric_error(file_, at(index, what).number, what + " is out of range: " + l_text(index));
    return static_cast<int>(v);
  }

private:
  std::string l_text(std::size_t index) const { return index < lines_.size() ? lines_[index].text : std::string(); }
  const std::vector<TextLine>& lines_;
  const std::filesystem::path& file_;
};

std::vector<double> read_angles(NumberStream& in, int count, const std::string& what, const std::filesystem::path& file) {
  std::vector<double> a;
  for (int i = 0; i < count; ++i) {
    a.push_back(in.next(what + " " + std::to_string(i + 1) + " of " + std::to_string(count)));
    if (i > 0 && !(a[i] > a[i - 1]))
      photometric_error(file, in.last_line(), what + "s must increase; wrong Mc or Ng in the header?");
  }
  return a;
}

}  // namespace

PhotometricData read_eulumdat(const std::filesystem::path& file) { return parse_eulumdat(read_text_file(file), file); }

PhotometricData parse_eulumdat(const std::string& text, const std::filesystem::path& file) {
  const std::vector<TextLine> lines = split_lines(text);
  const LdtLines ldt(lines, file);
  // Fields by 0-based line index (spec numbering minus one).
  const int isym = ldt.integer(2, "symmetry indicator Isym");
  if (isym < 0 || isym > 4) photometric_error(file, ldt.at(2, "").number, "Isym must be 0..4");
  const int mc = ldt.integer(3, "number of C planes Mc");
  const int ng = ldt.integer(5, "number of intensities per plane Ng");
  if (mc < 1) photometric_error(file, ldt.at(3, "").number, "Mc must be >= 1");
  if (ng < 2) photometric_error(file, ldt.at(5, "").number, "Ng must be >= 2");
  if ((isym == 2 && mc % 2 != 0) || ((isym == 3 || isym == 4) && mc % 4 != 0))
    photometric_error(
        file, ldt.at(3, "").number,
        "Mc = " + std::to_string(mc) + " cannot be split as symmetry Isym = " + std::to_string(isym) + " needs");
  for (std::size_t i = 12; i <= 20; ++i) ldt.number(i, "luminaire dimension");
  const double lorl = ldt.number(22, "light output ratio LORL");
  const double conversion = ldt.number(23, "conversion factor for luminous intensities");
  ldt.number(24, "tilt of luminaire during measurement");
  const int sets = ldt.integer(25, "number of lamp sets");
  if (sets < 1) photometric_error(file, ldt.at(25, "").number, "at least one lamp set is needed (its flux scales cd/klm)");
  const double lamp_flux = ldt.number(28, "total luminous flux of lamp set 1");
  for (int s = 0; s < sets; ++s) {
    std::size_t base = 26 + 6 * static_cast<std::size_t>(s);
    ldt.number(base, "number of lamps");
    ldt.at(base + 1, "type of lamps");
    ldt.number(base + 2, "total luminous flux of lamps");
    ldt.at(base + 5, "wattage including ballast");
  }

  NumberStream in(lines, 26 + 6 * static_cast<std::size_t>(sets), file, true);
  for (int k = 0; k < 10; ++k) in.next("direct ratio " + std::to_string(k + 1) + " of 10");
  const std::vector<double> c_angles = read_angles(in, mc, "C angle", file);
  const int c_line = in.last_line();
  const std::vector<double> g_angles = read_angles(in, ng, "gamma angle", file);
  if (g_angles.front() < -kTol || g_angles.back() > 180 + kTol)
    photometric_error(file, in.last_line(), "gamma angles must lie in 0..180");

  std::vector<double> planes;
  switch (isym) {
    case 0: planes = c_angles; break;
    case 1: planes = {0.0}; break;
    case 2: planes.assign(c_angles.begin(), c_angles.begin() + mc / 2 + 1); break;
    case 3:
      for (int j = 0; j <= mc / 2; ++j) {
        int idx = 3 * mc / 4 + j;
        planes.push_back(idx < mc ? c_angles[static_cast<std::size_t>(idx)] - 360.0
                                  : c_angles[static_cast<std::size_t>(idx - mc)]);
      }
      break;
    case 4: planes.assign(c_angles.begin(), c_angles.begin() + mc / 4 + 1); break;
  }
  const bool ok = (isym != 2 || (near(planes.front(), 0) && near(planes.back(), 180))) &&
      (isym != 3 || (near(planes.front(), -90) && near(planes.back(), 90))) &&
      (isym != 4 || (near(planes.front(), 0) && near(planes.back(), 90)));
  if (!ok)
    photometric_error(file, c_line, "C angles do not give the planes symmetry Isym = " + std::to_string(isym) + " stores");

  const double scale = conversion * lamp_flux / 1000.0;
  const std::size_t stored = planes.size();
  std::vector<std::vector<double>> cd(stored);
  for (std::size_t p = 0; p < stored; ++p)
    for (int g = 0; g < ng; ++g) {
      double v = in.next("intensity " + std::to_string(p * static_cast<std::size_t>(ng) + static_cast<std::size_t>(g) + 1) +
                         " of " + std::to_string(stored * static_cast<std::size_t>(ng)) + " (truncated data)");
      if (v < 0) photometric_error(file, in.last_line(), "luminous intensities must be >= 0");
      cd[p].push_back(v * scale);
    }
  if (!in.at_end())
    photometric_error(file, in.line(),
                      "wrong counts: values continue after the " + std::to_string(stored) + " x " + std::to_string(ng) +
                          " intensities that Isym and Mc, Ng announce");

  switch (isym) {
    case 2: mirror_planes(planes, cd, 180, true); break;
    case 3: mirror_planes(planes, cd, 90, true); break;
    case 4:
      mirror_planes(planes, cd, 90, true);
      mirror_planes(planes, cd, 180, true);
      break;
    default: break;
  }
  if (isym == 0 && near(planes.back() - planes.front(), 360)) {
    planes.pop_back();
    cd.pop_back();
  }
  PhotometricData out{PhotometricWeb(PhotometricSystem::C, planes, g_angles, cd, true), lamp_flux * lorl / 100.0,
                      std::nullopt, "EULUMDAT", file};
  return out;
}

}  // namespace vst::lights
