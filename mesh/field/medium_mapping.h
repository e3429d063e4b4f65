#pragma once
// Maps a cell-centred grid field onto per-tet averages that conserve the volume integral:
// the average over tet T is (1/|T|) * sum_c f_c |T ∩ c|, with |T ∩ c| the exact overlap volume
// of the tet with the axis-aligned cell (convex clipping), never point sampling.
#include <array>
#include <cstddef>
#include <vector>

#include "mesh/field/grid_field.h"
#include "mesh/tet_mesh.h"

namespace vst::mesh {

// What the mapping left out and how exact it was. The overlaps are exact up to round-off, so
// the two error figures are round-off measures (~1e-15 .. 1e-12), not discretisation errors.
struct MappingReport {
  double max_uncovered_fraction = 0;  // largest fraction of a tet's volume outside the grid
  std::size_t tets_partly_outside = 0;
  double max_solid_fraction = 0;  // largest fraction of a tet's volume in solid cells
  std::size_t tets_touching_solid = 0;
  std::size_t degenerate_tets = 0;  // zero volume: average set to 0
  // |∫tets - ∫grid∩domain| / ∫grid∩domain, frame max: ∫tets = Σ_t avg_t |T| in tet order,
  // ∫grid∩domain = Σ_c f_c W_c in cell order with W_c = Σ_t |T ∩ c| (solid cells excluded).
  double integral_rel_error = 0;
  // max_t |Σ pieces of t (inside, solid and outside the grid) - |T|| / |T|: how well the
  // clipped pieces tile each tet, against its determinant volume.
  double clip_volume_rel_error = 0;
};

// frames[f][t]: average of frame f over tet t, in the field's unit. Parts of a tet outside the
// grid or in solid cells count as zero (reported). OpenMP over tets; the result is bit for bit
// the same for any thread count. Validates the field (vst::Error InputFile); tets may have
// either orientation; a zero-volume tet gets 0 (counted in degenerate_tets).
std::vector<std::vector<double>> map_field_to_tets(const TetMesh& mesh, const GridField& field,
                                                   MappingReport* report = nullptr);

// Exact volume of the intersection of tet (a,b,c,d) (either orientation) with the box
// [lo, hi], up to round-off (~1e-16 relative to the tet); 0 for an empty or flat box.
double tet_box_overlap_volume(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                              const glm::dvec3& lo, const glm::dvec3& hi);

// Largest and smallest cell value (over all frames) of the cells that overlap [lo, hi]:
// the refinement criterion's query. Precomputes a per-cell max/min over frames. A cell that
// only touches the box at a face does not count, except for a box that is flat there (a point
// on a face belongs to the cell above it). Solid cells are ignored. Keeps a reference to
// `field`, which must outlive the query.
class FieldRangeQuery {
public:
  explicit FieldRangeQuery(const GridField& field);
  // {min, max}; {0, 0} where the box misses the grid or meets only solid cells.
  std::array<double, 2> range(const glm::dvec3& lo, const glm::dvec3& hi) const;
  double smallest_cell_edge() const;

private:
  const GridField& field_;
  std::vector<double> cell_min_, cell_max_;
};

}  // namespace vst::mesh
