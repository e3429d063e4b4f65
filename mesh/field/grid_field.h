#pragma once
// A CFD scalar field on a rectilinear grid of cells (cell-centred values, possibly stretched
// spacing), with one or more time frames: what FDS and the grid-file reader give the mesh
// stage. Values are per cell, i fastest, then j, then k (Fortran order, as FDS writes).
//
// | member   | unit                    | meaning                                         |
// |----------|-------------------------|-------------------------------------------------|
// | x, y, z  | m                       | cell-face (node) coordinates, strictly increasing|
// | times    | s                       | frame times, strictly increasing                 |
// | quantity | -                       | SootDensity (kg/m^3) or Extinction (1/m)         |
// | frames   | kg/m^3 or 1/m           | frames[f][i + nx*(j + ny*k)], finite and >= 0    |
// | solid    | -                       | optional mask: 1 = cell inside an obstruction    |
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/case.h"

namespace vst::mesh {

struct GridField {
  std::vector<double> x, y, z;
  std::vector<double> times;
  MediumSettings::Quantity quantity = MediumSettings::Quantity::SootDensity;
  std::vector<std::vector<double>> frames;
  std::vector<std::uint8_t> solid;  // empty = no masked cells
  std::string source;               // file it came from, for messages

  int nx() const { return int(x.size()) - 1; }
  int ny() const { return int(y.size()) - 1; }
  int nz() const { return int(z.size()) - 1; }
  std::size_t num_cells() const { return std::size_t(nx()) * ny() * nz(); }
  std::size_t index(int i, int j, int k) const { return std::size_t(i) + std::size_t(nx()) * (j + std::size_t(ny()) * k); }
  glm::dvec3 lo() const { return {x.front(), y.front(), z.front()}; }
  glm::dvec3 hi() const { return {x.back(), y.back(), z.back()}; }

  // Throws vst::Error(InputFile, naming `source`) if coordinates are not increasing, sizes
  // disagree, or a value is NaN, infinite or negative (with frame and cell).
  void validate() const;
};

}  // namespace vst::mesh
