// OpenFOAM export (validation/openfoam_export.h): the face lists OpenFOAM requires of a
// polyMesh, checked on one- and two-tet meshes, and the ASCII readers of openfoam_import.h.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/tet_mesh.h"
#include "validation/openfoam_export.h"
#include "validation/openfoam_import.h"

namespace vst::validation::openfoam {
namespace {

// Boundary faces on the plane z = 0 go to patch 1 ("floor"), the rest to patch 0 ("walls").
PolyMesh poly(mesh::TetMesh& m) {
  mesh::build_connectivity(m);
  std::vector<int> patch(m.boundary_faces.size());
  for (std::size_t b = 0; b < patch.size(); ++b) {
    const auto& f = m.boundary_faces[b];
    patch[b] =
        m.points[std::size_t(f[0])].z == 0 && m.points[std::size_t(f[1])].z == 0 && m.points[std::size_t(f[2])].z == 0;
  }
  return make_poly_mesh(m, patch, {"walls", "floor"});
}

glm::dvec3 area_vector(const PolyMesh& pm, std::size_t f) {  // right-hand rule, |.| = area
  const auto& v = pm.faces[f];
  const glm::dvec3 a = pm.points[std::size_t(v[0])], b = pm.points[std::size_t(v[1])], c = pm.points[std::size_t(v[2])];
  return 0.5 * glm::cross(b - a, c - a);
}
glm::dvec3 centre(const PolyMesh& pm, std::size_t f) {
  const auto& v = pm.faces[f];
  return (pm.points[std::size_t(v[0])] + pm.points[std::size_t(v[1])] + pm.points[std::size_t(v[2])]) / 3.0;
}

// The invariants OpenFOAM's checkMesh tests: upper-triangular internal faces, boundary faces
// after them in contiguous patches, normals out of the owner (towards the neighbour), each
// cell closed (its outward area vectors sum to zero) and bounded by four faces.
void check_invariants(const mesh::TetMesh& m, const PolyMesh& pm) {
  ASSERT_EQ(pm.owner.size(), pm.faces.size());
  ASSERT_EQ(pm.num_cells, m.num_tets());
  for (std::size_t f = 0; f < pm.num_internal(); ++f) {
    EXPECT_LT(pm.owner[f], pm.neighbour[f]);
    if (f > 0) {
      const bool ordered =
          pm.owner[f - 1] < pm.owner[f] || (pm.owner[f - 1] == pm.owner[f] && pm.neighbour[f - 1] < pm.neighbour[f]);
      EXPECT_TRUE(ordered) << "internal face " << f;
    }
    const glm::dvec3 d = m.tet_centroid(std::size_t(pm.neighbour[f])) - m.tet_centroid(std::size_t(pm.owner[f]));
    EXPECT_GT(glm::dot(area_vector(pm, f), d), 0) << "internal face " << f << " points into its owner";
  }
  std::size_t next = pm.num_internal();
  for (const auto& p : pm.patches) {
    EXPECT_EQ(p.start, next) << p.name;
    next += p.size;
  }
  EXPECT_EQ(next, pm.faces.size());
  EXPECT_EQ(pm.boundary_face.size(), pm.faces.size() - pm.num_internal());
  std::vector<glm::dvec3> closure(pm.num_cells, glm::dvec3(0));
  std::vector<int> count(pm.num_cells, 0);
  for (std::size_t f = 0; f < pm.faces.size(); ++f) {
    const glm::dvec3 S = area_vector(pm, f);
    const auto o = std::size_t(pm.owner[f]);
    closure[o] += S;
    ++count[o];
    if (f < pm.num_internal()) {
      closure[std::size_t(pm.neighbour[f])] -= S;
      ++count[std::size_t(pm.neighbour[f])];
    } else {
      EXPECT_GT(glm::dot(S, centre(pm, f) - m.tet_centroid(o)), 0) << "boundary face " << f << " points into the domain";
    }
  }
  for (std::size_t c = 0; c < pm.num_cells; ++c) {
    EXPECT_EQ(count[c], 4) << "cell " << c;
    EXPECT_LT(glm::length(closure[c]), 1e-14) << "cell " << c << " not closed";
  }
}

TEST(OpenFoamExport, OneTetHasFourBoundaryFacesAndNoInternalFace) {
  mesh::TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{0, 1, 2, 3}};
  const PolyMesh pm = poly(m);
  EXPECT_EQ(pm.faces.size(), 4u);
  EXPECT_EQ(pm.num_internal(), 0u);
  ASSERT_EQ(pm.patches.size(), 2u);
  EXPECT_EQ(pm.patches[0].size, 3u);  // walls
  EXPECT_EQ(pm.patches[1].size, 1u);  // floor: the face on z = 0, normal -z
  const glm::dvec3 S = area_vector(pm, pm.patches[1].start);
  EXPECT_NEAR(S.z, -0.5, 1e-15);
  check_invariants(m, pm);
}

TEST(OpenFoamExport, TwoTetsShareOneInternalFaceOwnedByTheLowerCell) {
  mesh::TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.tets = {{1, 2, 3, 4}, {0, 2, 1, 3}};  // the second is negatively oriented: build_connectivity flips it
  const PolyMesh pm = poly(m);
  EXPECT_EQ(pm.faces.size(), 7u);
  ASSERT_EQ(pm.num_internal(), 1u);
  EXPECT_EQ(pm.owner[0], 0);
  EXPECT_EQ(pm.neighbour[0], 1);
  EXPECT_EQ(pm.patches[0].size + pm.patches[1].size, 6u);
  EXPECT_EQ(pm.patches[1].size, 1u);
  // Within a patch, faces follow their owners.
  for (const auto& p : pm.patches)
    for (std::size_t k = 1; k < p.size; ++k) EXPECT_LE(pm.owner[p.start + k - 1], pm.owner[p.start + k]);
  check_invariants(m, pm);
}

TEST(OpenFoamImport, ReadsUniformListAndCompactFieldForms) {
  const std::string text =
      "FoamFile { version 2.0; format ascii; class volScalarField; object G; }\n"
      "dimensions [1 0 -3 0 0 0 0];\n/* block */ internalField nonuniform List<scalar> 3(1 2.5 -3e-2);\n"
      "boundaryField\n{\n  walls { type calculated; value nonuniform List<scalar> 2{7}; }\n"
      "  floor { type greyDiffusiveRadiation; sub { a 1; } value uniform 4; } // comment\n}\n";
  const ScalarField f = parse_scalar_field(text, 3, {{"walls", 2}, {"floor", 3}}, "test");
  EXPECT_EQ(f.internal, (std::vector<double>{1, 2.5, -0.03}));
  EXPECT_EQ(f.boundary.at("walls"), (std::vector<double>{7, 7}));
  EXPECT_EQ(f.boundary.at("floor"), (std::vector<double>{4, 4, 4}));
  EXPECT_THROW(parse_scalar_field(text, 4, {}, "test"), Error);  // wrong cell count
  const auto b = parse_boundary(
      "FoamFile { class polyBoundaryMesh; }\n2\n(\n walls { type wall; inGroups 1(wall); nFaces 3; startFace 1; }\n"
      " floor { type wall; nFaces 1; startFace 4; }\n)\n",
      "test");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[1].name, "floor");
  EXPECT_EQ(b[0].size, 3u);
  EXPECT_EQ(b[1].start, 4u);
}

}  // namespace
}  // namespace vst::validation::openfoam
