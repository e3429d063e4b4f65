#pragma once
// A luminous intensity distribution on a photometric web (the table of an IES or EULUMDAT file,
// expanded over its symmetries), in the luminaire's own frame.
//
// | quantity       | symbol  | unit | meaning                                                   |
// |----------------|---------|------|-----------------------------------------------------------|
// | luminaire frame| x, y, z | -    | x = C0 / length axis, y = C90 / width axis, z = up;        |
// |                |         |      | nadir (the luminaire's axis, photometric 0) = -z           |
// | plane angle    | phi     | deg  | angle of the half-plane about the system's polar axis      |
// | polar angle    | theta   | deg  | angle from the system's pole, 0..180                       |
// | intensity      | I       | cd   | bilinear in (phi, theta) between table nodes, 0 off-table  |
//
// Photometric systems (ANSI/IESNA LM-63-2002; CIE 121 for the A/B/C planes; Radiance source.cal for
// the B-angle convention):
//   C: pole = nadir -z; phi = C (anticlockwise from +x seen from above), theta = gamma.
//   B: polar axis = y (the luminaire's width axis); phi = V, the vertical angle, rotating the
//      plane from nadir towards +x; theta = 90 deg + H, H the horizontal angle towards +y.
//   A: polar axis = x (the length axis); phi = V rotating from nadir towards +y; theta = 90 + H,
//      H towards +x.
// So for A and B, (H, V) = (0, 0) is the nadir, the aiming axis Light::direction.
//
// Flux is the exact integral of the interpolant, ∫ I dOmega with dOmega = sin(theta) dtheta dphi
// (linear pieces against sin: closed form), e.g. 999.37 lm for the 5-degree table of a 1000 lm
// Lambertian downlight. Directions are sampled with density proportional to each cell's flux
// (uniform in phi and cos(theta) within a cell), which keeps I / pdf within a cell's variation.
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vst::lights {

enum class PhotometricSystem { C, B, A };

class PhotometricWeb {
public:
  // planes: phi in degrees ascending; one plane = rotational symmetry about the pole. periodic:
  // planes cover a full turn (the interval from the last plane to first + 360 is interpolated).
  // polars: theta in degrees ascending within [0, 180]. candela[plane][polar] >= 0.
  PhotometricWeb(PhotometricSystem system, std::vector<double> planes, std::vector<double> polars,
                 std::vector<std::vector<double>> candela, bool periodic);

  PhotometricSystem system() const { return system_; }
  const std::vector<double>& planes() const { return planes_; }
  const std::vector<double>& polars() const { return polars_; }
  const std::vector<std::vector<double>>& candela() const { return cd_; }
  bool periodic() const { return periodic_; }

  // Intensity towards a unit direction in the luminaire frame.
  double intensity(const glm::dvec3& local_direction) const;
  // (phi, theta) in degrees of a local direction, and back.
  glm::dvec2 angles(const glm::dvec3& local_direction) const;
  glm::dvec3 direction(double phi_deg, double theta_deg) const;

  double flux() const { return flux_; }  // lm (for cd values)
  double max_intensity() const;
  // Direction (local frame) with density pdf (1/sr) proportional to the cell fluxes.
  glm::dvec3 sample(glm::dvec2 u, double* pdf) const;
  double pdf(const glm::dvec3& local_direction) const;
  // Multiplies every candela value (multipliers, tilt, lamp flux).
  void scale(double factor);

private:
  struct Cell {
    double phi0, phi1, theta0, theta1;  // radians
    double flux;
  };
  bool locate(double phi, double theta, std::size_t* plane, double* s, std::size_t* polar, double* t) const;
  double polar_angle(const glm::dvec3& local_direction) const;  // degrees from the pole
  // The polar interval j with polars_[j] <= theta < polars_[j + 1] (theta within the table),
  // as std::upper_bound finds it: a division where the angles are evenly spaced.
  std::size_t polar_interval(double theta) const;
  int cell_index(double phi, double theta) const;
  void build_cells();

  PhotometricSystem system_;
  std::vector<double> planes_, polars_;  // degrees
  std::vector<std::vector<double>> cd_;
  bool periodic_;
  std::vector<Cell> cells_;
  std::vector<double> cdf_;
  double flux_ = 0;
  double polar_step_ = 0;  // degrees, where the polar angles are evenly spaced (else 0)
};

// Reflection of a set of planes about `axis` (deg): adds phi' = 2 axis - phi for every plane,
// merges, and (periodic) wraps into [0, 360). Used to expand files' lateral symmetries.
void mirror_planes(std::vector<double>& planes, std::vector<std::vector<double>>& candela, double axis, bool wrap_to_turn);
// theta' = 180 - theta reflection of the polar angles (Type A/B files giving only H >= 0).
void mirror_polars(std::vector<double>& polars, std::vector<std::vector<double>>& candela);

}  // namespace vst::lights
