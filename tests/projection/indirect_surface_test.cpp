// Seam-free indirect light: the interpolated collided irradiance is continuous across patch
// edges within a plane, is not mixed across corners or with black patches, reproduces a uniform
// field exactly, and the local reflectance turns it into radiance.
#include "projection/indirect_surface.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "tests/projection/scene_fixture.h"

namespace vst::projection {
namespace {

using testing::BoxScene;

constexpr double kPi = std::numbers::pi;

struct Fixture {
  BoxScene s;
  int sign = -1;   // the sign region's patch
  int black = -1;  // a black region's patch
  std::unique_ptr<SurfaceShading> shading;
  solver::FrameSolution frame;
};

// A 1 m box, grey walls (rho 0.5), a sign (rho 0.8) on the wall x = 1 and a black patch
// (rho 0) on the wall y = 1; E_c per patch given by `E(patch)`.
Fixture make(const std::function<double(const mesh::Patch&, int)>& E) {
  Fixture f;
  testing::BoxSceneOptions o;
  f.s = testing::make_box_scene(o);
  f.s.c.materials[0].reflectance = Rgb(0.5);
  Material sign;
  sign.name = "sign";
  sign.reflectance = Rgb(0.8);
  Material black;
  black.name = "black";
  black.reflectance = Rgb(0.0);
  testing::add_region(f.s, "sign", {1, 0.25, 0.25}, {1, 0.75, 0.75}, testing::add_material(f.s, sign));
  f.sign = int(f.s.file.mesh.patches.size()) - 1;
  testing::add_region(f.s, "black", {0.25, 1, 0.25}, {0.75, 1, 0.75}, testing::add_material(f.s, black));
  f.black = int(f.s.file.mesh.patches.size()) - 1;
  const auto bands = optics::BandSet::from_settings(f.s.c.solver);
  f.shading = std::make_unique<SurfaceShading>(f.s.c, f.s.file, bands);
  const auto& patches = f.s.file.mesh.patches;
  f.frame.patch_radiance.assign(patches.size() * 3, 0.0);
  for (std::size_t p = 0; p < patches.size(); ++p)
    for (int b = 0; b < 3; ++b)
      f.frame.patch_radiance[p * 3 + std::size_t(b)] =
          f.shading->patch(std::int32_t(p)).reflectance[b] * E(patches[p], int(p)) / kPi;
  return f;
}

glm::dvec3 point_on(const mesh::TetMesh& m, std::size_t face, double u, double v) {
  if (u + v > 1) u = 1 - u, v = 1 - v;
  const auto& t = m.boundary_faces[face];
  const glm::dvec3 a = m.points[std::size_t(t[0])], b = m.points[std::size_t(t[1])], c = m.points[std::size_t(t[2])];
  return a + u * (b - a) + v * (c - a);
}

TEST(IndirectSurface, UniformIrradianceGivesEachPatchItsOwnRadiance) {
  Fixture f = make([](const mesh::Patch&, int) { return 10.0; });
  const IndirectSurface is(f.s.file.mesh, *f.shading, f.frame, 3);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const auto& m = f.s.file.mesh;
  for (std::size_t face = 0; face < m.boundary_faces.size(); ++face) {
    double L[3] = {0, 0, 0};
    is.add_radiance(std::int32_t(face), point_on(m, face, u(rng), u(rng)), L);
    const int p = m.boundary_face_patch[face];
    const double rho = f.shading->patch(p).reflectance[0];
    EXPECT_NEAR(L[0], rho * 10.0 / kPi, 1e-12) << "patch " << p;
  }
}

TEST(IndirectSurface, NoSeamsWithinAPlaneAndNoMixingAcrossCorners) {
  // The sign patch carries twice the irradiance of its wall; the floor (z = 0) half of it.
  Fixture f0 = make([](const mesh::Patch&, int) { return 0.0; });
  const int sign = f0.sign;
  Fixture f = make([sign](const mesh::Patch& p, int i) {
    if (i == sign) return 20.0;
    if (p.normal.z < -0.5) return 5.0;  // floor: normal out of the fluid points down
    return 10.0;
  });
  const IndirectSurface is(f.s.file.mesh, *f.shading, f.frame, 3);
  const auto& m = f.s.file.mesh;
  // Every edge shared by two boundary faces of one plane: the same E from both sides.
  std::map<std::pair<int, int>, std::vector<std::pair<std::size_t, int>>> edges;  // edge -> (face, first corner)
  for (std::size_t face = 0; face < m.boundary_faces.size(); ++face)
    for (int c = 0; c < 3; ++c) {
      const int a = m.boundary_faces[face][std::size_t(c)], b = m.boundary_faces[face][std::size_t((c + 1) % 3)];
      edges[{std::min(a, b), std::max(a, b)}].push_back({face, c});
    }
  int checked = 0;
  for (const auto& [e, users] : edges) {
    if (users.size() != 2) continue;
    const auto [f1, c1] = users[0];
    const auto [f2, c2] = users[1];
    const int s1 = m.patches[std::size_t(m.boundary_face_patch[f1])].surface;
    const int s2 = m.patches[std::size_t(m.boundary_face_patch[f2])].surface;
    const glm::dvec3 mid = 0.5 * (m.points[std::size_t(e.first)] + m.points[std::size_t(e.second)]);
    double L1[3] = {0, 0, 0}, L2[3] = {0, 0, 0};
    is.add_radiance(std::int32_t(f1), mid, L1);
    is.add_radiance(std::int32_t(f2), mid, L2);
    const double rho1 = f.shading->patch(m.boundary_face_patch[f1]).reflectance[0];
    const double rho2 = f.shading->patch(m.boundary_face_patch[f2]).reflectance[0];
    if (rho1 == 0 || rho2 == 0) continue;
    if (s1 == s2) {
      EXPECT_NEAR(L1[0] / rho1, L2[0] / rho2, 1e-12) << "seam at edge " << e.first << "-" << e.second;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  // The floor keeps E = 5 right up to its edges (corners are not averaged across planes), and
  // the walls around the black patch keep E = 10 (a black patch has no E to give).
  for (std::size_t face = 0; face < m.boundary_faces.size(); ++face) {
    const int p = m.boundary_face_patch[face];
    const mesh::Patch& patch = m.patches[std::size_t(p)];
    if (p == f.black) continue;  // its own E is undefined (and its radiance 0)
    for (int c = 0; c < 3; ++c) {
      const double E = is.corner_irradiance(std::int32_t(face), c, 0);
      if (patch.normal.z < -0.5) { EXPECT_EQ(E, 5.0); }
      if (patch.normal.y > 0.5) { EXPECT_NEAR(E, 10.0, 1e-12); }
      EXPECT_GE(E, 5.0 - 1e-12);
      EXPECT_LE(E, 20.0 + 1e-12);
    }
  }
}

}  // namespace
}  // namespace vst::projection
