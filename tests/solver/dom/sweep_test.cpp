// Sweep order: every cell once, each after the upwind neighbours it reads (except lagged
// faces); face area vectors antisymmetric; a vacuum sweep carries a boundary value unchanged.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "solver/dom/angular_set.h"
#include "solver/dom/sweep.h"
#include "tests/solver/dom/dom_scenes.h"

namespace vst::dom {
namespace {

void check_order(const SweepGeometry& g, const glm::dvec3& s, const SweepOrder& o) {
  const std::size_t nt = g.num_tets();
  ASSERT_EQ(o.order.size(), nt);
  std::vector<std::int32_t> pos(nt, -1);
  for (std::size_t i = 0; i < nt; ++i) {
    ASSERT_EQ(pos[std::size_t(o.order[i])], -1);
    pos[std::size_t(o.order[i])] = std::int32_t(i);
  }
  std::size_t lag = 0;
  for (std::size_t t = 0; t < nt; ++t)
    for (int f = 0; f < 4; ++f) {
      const auto u = g.mesh.neighbors[t][std::size_t(f)];
      if (u < 0 || face_flux(s, g.area[t][std::size_t(f)]) >= 0) continue;
      if (pos[std::size_t(u)] > pos[t]) ++lag;  // must be listed as lagged
    }
  EXPECT_EQ(lag, o.lagged.size());
}

TEST(Sweep, OrderIsUpwindOnRegularAndJitteredMeshes) {
  for (double jitter : {0.0, 0.3}) {
    testing::GreyBox box;
    box.cells = {5, 4, 3};
    box.node_jitter = jitter;
    testing::Scene sc(box);
    const SweepGeometry g(sc.domain.mesh);
    for (std::size_t t = 0; t < g.num_tets(); ++t)
      for (int f = 0; f < 4; ++f) {
        const auto u = sc.domain.mesh.neighbors[t][std::size_t(f)];
        if (u < 0) continue;
        bool found = false;
        for (int h = 0; h < 4; ++h)
          if (sc.domain.mesh.neighbors[std::size_t(u)][std::size_t(h)] == std::int32_t(t)) {
            EXPECT_EQ(g.area[std::size_t(u)][std::size_t(h)], -g.area[t][std::size_t(f)]);
            found = true;
          }
        EXPECT_TRUE(found);
      }
    const AngularSet q = make_angular_set("S8");
    std::size_t lagged = 0;
    for (const auto& s : q.dir) {
      const SweepOrder o = sweep_order(g, s);
      check_order(g, s, o);
      lagged += o.lagged.size();
    }
    std::printf("jitter %.1f: %zu lagged faces over 80 directions\n", jitter, lagged);
    if (jitter == 0) {
      EXPECT_EQ(lagged, 0u);  // a Kuhn grid has no cycles
    }
  }
}

TEST(Sweep, VacuumCarriesABoundaryValueExactly) {
  testing::GreyBox box;
  testing::Scene sc(box);
  const SweepGeometry g(sc.domain.mesh);
  const std::size_t nt = g.num_tets(), nb = g.num_boundary_faces();
  for (Scheme scheme : {Scheme::Step, Scheme::Exponential}) {
    const glm::dvec3 s = glm::normalize(glm::dvec3{0.3, 0.5, 0.81});
    const SweepOrder o = sweep_order(g, s);
    std::vector<double> src(nt, 0.0), beta(nt, 0.0), bin(nb, 2.5), cell(nt), face(nt), bout(nb, -1);
    sweep_direction(g, o, scheme, s, src.data(), beta.data(), bin.data(), nullptr, cell.data(), face.data(), bout.data(),
                    nullptr);
    for (double v : cell) EXPECT_NEAR(v, 2.5, 1e-13);
  }
}

TEST(Sweep, ThickCellsGoToTheLocalEquilibrium) {
  testing::GreyBox box;
  testing::Scene sc(box);
  const SweepGeometry g(sc.domain.mesh);
  const std::size_t nt = g.num_tets(), nb = g.num_boundary_faces();
  const glm::dvec3 s = glm::normalize(glm::dvec3{0.3, -0.5, 0.81});
  const SweepOrder o = sweep_order(g, s);
  for (Scheme scheme : {Scheme::Step, Scheme::Exponential}) {
    std::vector<double> src(nt, 7e4), beta(nt, 1e4), bin(nb, 0.0), cell(nt), face(nt), bout(nb, 0);
    sweep_direction(g, o, scheme, s, src.data(), beta.data(), bin.data(), nullptr, cell.data(), face.data(), bout.data(),
                    nullptr);
    for (std::size_t t = 0; t < nt; ++t) {
      EXPECT_GE(cell[t], 0);
      EXPECT_LE(cell[t], 7.0 + 1e-12);
    }
  }
}

}  // namespace
}  // namespace vst::dom
