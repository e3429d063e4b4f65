#pragma once
// The far field of direct wall irradiance, once per frame: the counterpart of far_scatter.h
// for the wall shading at view-ray hits. Per boundary face, the direct irradiance on its plane
// from every surface node far from it is stored as one quadratic (P2) field over the triangle;
// a wall hit evaluates it and adds the near nodes exactly (view_direct.h: exact walks where a
// shadow edge crosses the owning tet, so shadows on walls stay as sharp as before).
//
// | setting (keys as far_scatter.h)  | default | meaning                                       |
// |----------------------------------|---------|-----------------------------------------------|
// | max_size_ratio                   | 0.2     | face diameter / distance above which a node   |
// |                                  |         | stays exact; 0: off                           |
// | check_tolerance                  | 1e-3    | largest relative error of the P2 field at the |
// |                                  |         | face centroid                                 |
//
// Field per band: E(x) = sum over far nodes of I_n(-w) e^{-g r} cos_n / r^2 (lx), cos_n the
// cosine at the face's inward normal; at the 3 vertices (g from the light depth) and 3 edge
// midpoints (g the edge mean), as the exact path interpolates g over the face. A node is far
// for a face only if its 3 vertices see it, it lies in front of the face's plane (no cosine
// kink on the face), it is not in the owning tet, and both the size rule and the centroid
// check hold.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mesh/tet_mesh.h"
#include "solver/direct/far_scatter.h"
#include "solver/direct/light_depth.h"
#include "solver/direct/scene_lights.h"

namespace vst::direct {

class FarSurface : public FarField {
public:
  FarSurface() = default;  // no far field: every surface node exact
  FarSurface(const mesh::TetMesh& mesh, const SceneLights& lights, const LightDepth& depth, FarScatterSettings settings = {});
  // E at the face's barycentric coordinates mu (weights of boundary_faces[b][0..2]; P2 points
  // vertices 0..2, edges 01, 02, 12), band (lx).
  double eval(std::int32_t b, int band, const double* mu) const;
};

}  // namespace vst::direct
