#pragma once
// CIE 1931 2° standard observer and the Rec.709 / sRGB colour space: the colorimetry every band
// set is built on.
//
// | quantity            | symbol      | unit            | note                                     |
// |---------------------|-------------|-----------------|------------------------------------------|
// | wavelength          | lambda      | m               | table 380-780 nm at 5 nm, 0 outside      |
// | colour matching     | xbar, ybar, zbar | -          | ybar = V(lambda), photopic efficiency    |
// | luminous efficacy   | K_m         | lm/W            | 683 (CIE, SI definition of the candela)  |
// | chromaticity        | x, y        | -               | x = X/(X+Y+Z), y = Y/(X+Y+Z)             |
// | Rec.709 primaries   | R,G,B       | -               | (0.64,0.33) (0.30,0.60) (0.15,0.06), D65 |
//
// The table is the data file solver/optics/data/cie1931_2deg_5nm.csv (source named in its
// header). Values between samples are interpolated linearly, so
// integrals over it are exact integrals of that piecewise-linear function.
#include <filesystem>
#include <optional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vst::optics {

inline constexpr double kLuminousEfficacy = 683.0;  // lm/W, K_m of photopic vision

class CieObserver {
public:
  // The shipped CIE 1931 2° table, read once (thread-safe) from $VST_DATA_DIR if set, else the
  // installed share/vst, else the build's solver/optics/data (core/data_dir.h).
  static const CieObserver& cie1931();
  // Reads a "wavelength_nm,xbar,ybar,zbar" table ('#' comments). Throws vst::Error(InputFile)
  // naming file and line on malformed rows, unequal spacing or a too-short table.
  static CieObserver from_file(const std::filesystem::path& file);

  double min_wavelength() const;                // m
  double max_wavelength() const;                // m
  glm::dvec3 xyz_bar(double wavelength) const;  // (xbar, ybar, zbar) at lambda [m]
  double V(double wavelength) const { return xyz_bar(wavelength).y; }
  // Integral of (xbar, ybar, zbar) d lambda over [lo, hi] (m; result in m).
  glm::dvec3 integrate(double lo, double hi) const;
  // Integral of (xbar, ybar, zbar) * lambda d lambda over [lo, hi] (m^2), for centroids.
  glm::dvec3 integrate_weighted(double lo, double hi) const;
  // Chromaticity of the spectrum locus at lambda.
  glm::dvec2 locus(double wavelength) const;
  // Dominant wavelength of a colour of chromaticity xy seen against white (CIE 015 colorimetry): where
  // the ray white -> xy meets the spectrum locus. Empty for purples (ray ends on the purple line).
  std::optional<double> dominant_wavelength(glm::dvec2 xy, glm::dvec2 white) const;

private:
  std::vector<double> lambda_;  // m, equally spaced
  std::vector<glm::dvec3> xyz_;
};

// Rec.709 (= sRGB primaries), white D65 (x, y) = (0.3127, 0.3290); the matrices follow from the
// primaries and white point (SMPTE RP 177) rather than rounded published digits.
glm::dvec2 rec709_primary(int channel);  // 0 = R, 1 = G, 2 = B
glm::dvec2 d65_white();
glm::dmat3 rec709_to_xyz();  // linear RGB -> XYZ, Y of white (1,1,1) = 1
glm::dmat3 xyz_to_rec709();

// ITU-R BT.709 luminance weights used for every photometric RGB quantity in VST:
// Y = 0.2126 R + 0.7152 G + 0.0722 B (cd/m^2 when R, G, B are band luminances).
inline constexpr double kLumaR = 0.2126, kLumaG = 0.7152, kLumaB = 0.0722;
inline double rec709_luminance(const glm::dvec3& rgb) { return kLumaR * rgb.x + kLumaG * rgb.y + kLumaB * rgb.z; }

// sRGB transfer function (IEC 61966-2-1): encoded value in [0,1] <-> linear.
double srgb_to_linear(double encoded);
double linear_to_srgb(double linear);

}  // namespace vst::optics
