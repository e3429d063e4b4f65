// Deterministic view direct light (view_direct.h, light_depth.h) against 1-D reference
// quadratures: homogeneous media (analytic transmittances; a ray passing 1 mm from the lamp),
// a two-valued medium and a shadowing obstruction (reference shadow transmittance by exact
// walks), and wall irradiance against the exact point-light formula of DirectLight.
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mesh/field/tet_walker.h"
#include "solver/direct/direct_light.h"
#include "solver/direct/light_depth.h"
#include "solver/direct/view_direct.h"
#include "solver/lights/point_light.h"
#include "solver/optics/phase.h"
#include "tests/solver/direct/scenes.h"

using namespace vst;
using namespace vst::direct;

namespace {

using direct::testing::walk_path;

// Reference single scattering of point light c (isotropic intensity I) along the walked path:
// composite Simpson with n intervals in theta (s = s_f + h tan theta, ds / r^2 = dtheta / h),
// eye transmittance from the segments, light transmittance t_light(x, wi, r, tet).
template <class TLight>
double reference(const MediumOptics& medium, const std::vector<PathSegment>& path, const glm::dvec3& o, const glm::dvec3& d,
                 const glm::dvec3& c, double I, int n, TLight&& t_light) {
  std::vector<double> tau0(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    tau0[i] = tau0[i - 1] + medium.extinction(path[i - 1].tet, 0) * (path[i - 1].t1 - path[i - 1].t0);
  const double t_end = path.back().t1;
  const double sf = glm::dot(c - o, d), h = glm::length(c - (o + sf * d));
  const double ta = std::atan2(-sf, h), tb = std::atan2(t_end - sf, h);
  auto f = [&](double theta) {
    const double s = std::clamp(sf + h * std::tan(theta), 0.0, t_end);
    std::size_t i = 0;
    while (i + 1 < path.size() && path[i].t1 < s) ++i;
    const PathSegment& g = path[i];
    const glm::dvec3 x = o + s * d, v = c - x;
    const double r = glm::length(v);
    const glm::dvec3 wi = v / r;
    const double t_eye = std::exp(-(tau0[i] + medium.extinction(g.tet, 0) * (s - g.t0)));
    return t_eye * medium.sigma_s(g.tet, 0) * medium.phase(0).eval(glm::dot(wi, d)) * I * t_light(x, wi, r, g.tet) / h;
  };
  const double step = (tb - ta) / n;
  double sum = f(ta) + f(tb);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(ta + i * step);
  return sum * step / 3.0;
}

struct Scene {
  mesh::TetMesh mesh;
  mesh::TetWalker walker;
  MediumOptics medium;
  SceneLights lights;
  Scene(mesh::TetMesh m, MediumOptics med, glm::dvec3 c, double I)
      : mesh(std::move(m)), walker(mesh), medium(std::move(med)) {
    lights.add(std::make_unique<lights::PointLight>("bulb", c, I, optics::BandSpectrum(1, 1.0)));
  }
};

}  // namespace

TEST(ViewDirect, HomogeneousPointLightMatchesReferenceIncludingNearLampRay) {
  const mesh::TetMesh m = direct::testing::box_mesh({8, 8, 6}, {0, 0, 0}, {4, 4, 3});
  const glm::dvec3 c(2.1, 1.9, 1.6);
  const double I = 200.0, beta = 0.5, sigma = 0.35;
  for (double g : {0.0, 0.7}) {
    Scene sc(m, direct::testing::grey_medium(m.num_tets(), beta - sigma, sigma, g), c, I);
    const LightDepth depth(sc.walker, sc.medium, sc.lights);
    const ViewDirect vd(sc.walker, sc.medium, sc.lights, depth);
    const glm::dvec3 o(0.3, 0.1, 1.55);
    // A ray through the room, and one aimed 1 mm past the lamp (the glow's peak).
    for (const glm::dvec3 target : {glm::dvec3(3.9, 3.5, 1.5), c + glm::dvec3(0, 0, 1e-3)}) {
      const glm::dvec3 d = glm::normalize(target - o);
      const std::vector<PathSegment> path = walk_path(sc.walker, o, d);
      ASSERT_GT(path.size(), 10u);
      const double ref =
          reference(sc.medium, path, o, d, c, I, 400000,
                    [&](const glm::dvec3&, const glm::dvec3&, double r, std::int32_t) { return std::exp(-beta * r); });
      const double got = vd.in_scatter_path(o, d, path)[0];
      if (getenv("VST_DBG")) {
        const ViewDirect fine(sc.walker, sc.medium, sc.lights, depth, ViewDirectSettings{0.01, 6, {}});
        const double ref2 =
            reference(sc.medium, path, o, d, c, I, 4000000,
                      [&](const glm::dvec3&, const glm::dvec3&, double r, std::int32_t) { return std::exp(-beta * r); });
        std::printf("fine rule %.10g, ref 4e6 %.10g\n", fine.in_scatter_path(o, d, path)[0], ref2);
      }
      std::printf("g %.1f: reference %.10g, deterministic %.10g, rel %.2e\n", g, ref, got, got / ref - 1);
      EXPECT_LT(std::abs(got / ref - 1), 1e-4);
    }
    EXPECT_EQ(vd.exact_walks(), 0u);  // no shadows: no walk in the view loop
  }
}

TEST(ViewDirect, TwoValuedMediumMatchesExactShadowWalks) {
  const mesh::TetMesh m = direct::testing::box_mesh({8, 8, 6}, {0, 0, 0}, {4, 4, 3});
  std::vector<double> kappa(m.num_tets()), sigma(m.num_tets());
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    const bool dense = m.tet_centroid(t).x > 2.0;
    kappa[t] = dense ? 0.3 : 0.05;
    sigma[t] = dense ? 0.6 : 0.2;
  }
  const glm::dvec3 c(2.1, 1.9, 1.6);
  Scene sc(m, MediumOptics(1, kappa, sigma, {optics::PhaseFunction(optics::HenyeyGreensteinPhase(0.5))}), c, 200.0);
  const LightDepth depth(sc.walker, sc.medium, sc.lights);
  const ViewDirect vd(sc.walker, sc.medium, sc.lights, depth);
  const Transmittance tr(sc.walker, sc.medium);
  const glm::dvec3 o(0.3, 0.1, 1.55), d = glm::normalize(glm::dvec3(1, 1, 0));
  const std::vector<PathSegment> path = walk_path(sc.walker, o, d);
  const double ref = reference(sc.medium, path, o, d, c, 200.0, 40000,
                               [&](const glm::dvec3& x, const glm::dvec3& wi, double r, std::int32_t t) {
                                 return tr.along(ScenePoint{x, t, -1}, wi, r)[0];
                               });
  const double got = vd.in_scatter_path(o, d, path)[0];
  std::printf("two-valued: reference %.8g, deterministic %.8g, rel %.2e\n", ref, got, got / ref - 1);
  // The interpolated path-mean extinction is exact in a homogeneous medium; here the lamp sits
  // 0.1 m from a tenfold step in sigma_s and the light's paths cross it at all angles, which
  // barycentric interpolation of tau / r follows to within 1 % (measured 0.8 %).
  EXPECT_LT(std::abs(got / ref - 1), 1e-2);
}

TEST(ViewDirect, ShadowOfAnObstructionMatchesExactShadowWalks) {
  // A 1 m block between the lamp and the middle of the ray: part of the ray is in its shadow.
  const std::vector<direct::testing::Box> block{{{1.5, 1.5, 0.0}, {2.5, 2.5, 1.5}}};
  const mesh::TetMesh m = direct::testing::box_mesh({8, 8, 6}, {0, 0, 0}, {4, 4, 3}, block);
  const glm::dvec3 c(2.0, 3.4, 1.0);
  Scene sc(m, direct::testing::grey_medium(m.num_tets(), 0.1, 0.3, 0.3), c, 100.0);
  const LightDepth depth(sc.walker, sc.medium, sc.lights);
  const ViewDirect vd(sc.walker, sc.medium, sc.lights, depth);
  const Transmittance tr(sc.walker, sc.medium);
  const glm::dvec3 o(0.2, 0.3, 0.6), d = glm::normalize(glm::dvec3(3.8, 0.5, 2.6) - o);
  const std::vector<PathSegment> path = walk_path(sc.walker, o, d);
  auto exact = [&](const glm::dvec3& x, const glm::dvec3& wi, double r, std::int32_t t) {
    return tr.along(ScenePoint{x, t, -1}, wi, r)[0];
  };
  const double ref = reference(sc.medium, path, o, d, c, 100.0, 40000, exact);
  const double lit =
      reference(sc.medium, path, o, d, c, 100.0, 40000,
                [&](const glm::dvec3&, const glm::dvec3&, double r, std::int32_t) { return std::exp(-0.4 * r); });
  const double got = vd.in_scatter_path(o, d, path)[0];
  std::printf("shadowed: reference %.8g (unshadowed %.8g), deterministic %.8g, rel %.2e, %zu shadow-plane tets, %llu "
              "exact walks\n",
              ref, lit, got, got / ref - 1, depth.shadow_tets(), static_cast<unsigned long long>(vd.exact_walks()));
  ASSERT_LT(ref, 0.9 * lit);  // the block does shade part of the ray
  ASSERT_GT(ref, 0.02 * lit);
  // The shadow's side in the smoke comes from the frame's shadow planes: no walk per view ray.
  EXPECT_GT(depth.shadow_tets(), 0u);
  EXPECT_EQ(vd.exact_walks(), 0u);
  EXPECT_LT(std::abs(got / ref - 1), 1e-3);

  // Wall irradiance: every boundary face's centroid against the exact formula (one shadow walk),
  // with every node exact (far field off) and with the stored far field (far_surface.h).
  const DirectLight dl(sc.walker, sc.medium, sc.lights);
  ViewDirectSettings exact_settings;
  exact_settings.far.max_size_ratio = 0;
  const ViewDirect all_exact(sc.walker, sc.medium, sc.lights, depth, exact_settings);
  ASSERT_TRUE(all_exact.far_surface().empty());
  ASSERT_GT(vd.far_surface().far_pairs(), 0u);
  for (const ViewDirect* view : {&all_exact, &vd}) {
    double worst = 0;
    int shaded = 0, missed = 0, mixed = 0;
    const std::uint64_t walks_before = view->exact_walks();
    for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
      int blocked = 0;
      for (const std::int32_t v : m.tets[std::size_t(m.boundary_face_tet[b])]) blocked += depth.blocked(0, v) ? 1 : 0;
      mixed += blocked > 0 && blocked < 4;
      glm::dvec3 x(0);
      for (int k = 0; k < 3; ++k) x += m.points[std::size_t(m.boundary_faces[b][std::size_t(k)])] / 3.0;
      const ScenePoint p{x, m.boundary_face_tet[b], std::int32_t(b)};
      const glm::dvec3 n = -m.boundary_face_normal(b);
      const double e_ref = dl.irradiance(p, n, 1)[0], e = view->irradiance(p, n)[0];
      const double rel = std::abs(e - e_ref) / std::max(e_ref, 1e-3);
      // A shadow sliver wholly inside a face whose 3 vertices see the lamp (the block's corner
      // grazing past, view_direct.h "Limits") is missed; everything else agrees to rounding.
      if (rel > 1e-9 && e_ref == 0 && e > 0) ++missed;
      else worst = std::max(worst, rel);
      shaded += e_ref == 0 && glm::dot(n, c - x) > 0;
    }
    const bool far = view == &vd;
    const std::uint64_t walks = view->exact_walks() - walks_before;
    std::printf("wall irradiance (%s): worst relative difference %.2e over %zu faces (%d in shadow, %d slivers missed); "
                "%d faces in mixed tets, %llu exact walks\n",
                far ? "far field" : "every node exact", worst, m.boundary_faces.size(), shaded, missed, mixed,
                static_cast<unsigned long long>(walks));
    EXPECT_GT(shaded, 0);
    // Where one straight edge of the block casts the shadow through a wall tet, its shadow plane
    // decides (no walk); the tets the shadow's corners cross keep exact walks.
    EXPECT_GT(walks, 0u);
    EXPECT_LT(walks, std::uint64_t(mixed) / 2);
    EXPECT_LE(missed, int(m.boundary_faces.size() / 100));
    // Exact: rounding. Far field: the centroid is where it was checked against the exact field
    // (far_tolerance 1e-3), plus its float storage.
    EXPECT_LT(worst, far ? 1.001e-3 : 1e-9);
  }
  // Off the centroids too (points towards each corner of each face, every node exact): where
  // a shadow plane decides instead of a walk it draws the same shadow.
  int points = 0, disagree = 0;
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b)
    for (int corner = 0; corner < 3; ++corner) {
      glm::dvec3 x(0);
      for (int k = 0; k < 3; ++k) x += (k == corner ? 0.8 : 0.1) * m.points[std::size_t(m.boundary_faces[b][std::size_t(k)])];
      const ScenePoint p{x, m.boundary_face_tet[b], std::int32_t(b)};
      const glm::dvec3 n = -m.boundary_face_normal(b);
      const double e_ref = dl.irradiance(p, n, 1)[0], e = all_exact.irradiance(p, n)[0];
      ++points;
      disagree += std::abs(e - e_ref) > 1e-9 * std::max(e_ref, 1e-3);
    }
  std::printf("wall irradiance off the centroids: %d of %d points differ from the exact walk\n", disagree, points);
  EXPECT_LE(disagree, points / 200);
}
