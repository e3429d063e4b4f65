#pragma once
// The discrete ordinates' ray effect with and without the first-collision split (issue 6;
// manifest row dom_ray_effect, implemented in dom_cases.cpp). The case: a small emitting
// [[surface]] (an area light of the direct engine) in a scattering box.
//
// | field          | unit | meaning                                                           |
// |----------------|------|-------------------------------------------------------------------|
// | monte_carlo    | lx   | per wall (-x +x -y +y -z +z; lamp patches left out): mean total   |
// |                |      | irradiance E of the unbiased path tracer (collided_only = false)  |
// | monte_carlo_se | lx   | its standard error (patches are independent, area-weighted)       |
// | split          | lx   | E_direct (ray-traced area light) + E_c (DOM, collided field)      |
// | no_split       | lx   | DOM alone, the lamp's exitance pi L a wall source of the DOM      |
// Band 0 only (the case has one band). `samples`: Monte Carlo paths per patch.
#include <string>
#include <vector>

#include "core/case.h"

namespace vst::validation {

struct RayEffect {
  std::vector<double> monte_carlo, monte_carlo_se, split, no_split;
  std::string note;  // tets, angles, sweeps of both solves
};

// Max relative error of values against the Monte Carlo wall means.
double ray_effect_error(const RayEffect& r, const std::vector<double>& values);

// Throws vst::Error(CaseFile) if the case has no emitting [[surface]] or more than one band.
RayEffect compare_ray_effect(const Case& c, int samples);

}  // namespace vst::validation
