#pragma once
// A rotationally symmetric photometric light's intensity tabulated along its axis, for the
// view's deterministic direct light (view_direct.h): the web (IES, EULUMDAT) is interpolated in
// its polar angle, an arccosine and a table search per direction, which was 10 % of a view of
// cases/corridor; the table answers with one square root and a linear blend.
//
// | parameter | default | unit | meaning                                                      |
// |-----------|---------|------|--------------------------------------------------------------|
// | size      | 4096    | -    | samples per hemisphere, uniform in t = sin(gamma / 2) about   |
// |           |         |      | the pole (and about the antipole below the equator): smooth   |
// |           |         |      | in gamma at both poles, 0.02 deg apart or closer              |
//
// Exactness: beyond the polar angle from which every knot of the web is 0 (the upper hemisphere
// of a downlight) the answer is 0, as the web's own interpolation gives; where either sample
// around a direction is 0 otherwise (a cut-off inside the web) the light's own function is
// evaluated, so the table never sends light where the light sends none (LightDepth counts such
// directions as unlit-but-seen). Elsewhere
// the blend of a web that is piecewise linear in gamma over 5-degree steps differs from it by
// < 1e-5 of the peak (tests/solver/direct/intensity_table_test.cpp). Webs with more than one
// C plane are not tabulated (make() gives none): their exact interpolation stays.
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "solver/lights/photometric_light.h"

namespace vst::direct {

class IntensityTable {
public:
  // The table of a rotationally symmetric web, or none (the light must outlive the table).
  static std::shared_ptr<const IntensityTable> make(const lights::PhotometricLight& light, int size = 4096);

  // Luminous intensity (cd) towards the unit direction leaving the light.
  double operator()(const glm::dvec3& direction) const;

private:
  IntensityTable(const lights::PhotometricLight& light, const glm::dvec3& axis, int size);

  const lights::PhotometricLight& light_;
  glm::dvec3 axis_{0};             // unit, the web's pole in world coordinates
  int n_ = 0;                      // samples per hemisphere
  double zero_cos_ = -2;           // cos gamma at and beyond which the web is 0 (every knot), or -2
  double scale_ = 0;               // (n - 1) / t_max
  std::vector<double> upper_, lower_;  // cd at t = i / scale_ from the pole, from the antipole
};

}  // namespace vst::direct
