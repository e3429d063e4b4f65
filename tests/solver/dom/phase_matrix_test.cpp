// Discrete phase matrix: after renormalisation every column conserves energy and asymmetry
// (Hunter & Guo 2012 constraints), the matrix stays symmetric and positive, up to g = 0.98.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "solver/dom/phase_matrix.h"

namespace vst::dom {
namespace {

TEST(PhaseMatrix, ConservesEnergyAndAsymmetry) {
  for (const char* sp : {"S4", "S8", "T3", "FDS100"})
    for (double g : {-0.7, 0.0, 0.5, 0.9, 0.98}) {
      SCOPED_TRACE(std::string(sp) + " g=" + std::to_string(g));
      const AngularSet q = make_angular_set(sp);
      const optics::PhaseFunction phase =
          g == 0 ? optics::PhaseFunction(optics::IsotropicPhase{}) : optics::PhaseFunction(optics::HenyeyGreensteinPhase(g));
      const PhaseMatrix pm = make_phase_matrix(q, phase);
      ASSERT_TRUE(pm.asymmetry_conserved);
      const int M = pm.size;
      for (int j = 0; j < M; ++j) {
        double E = 0, G = 0;
        for (int i = 0; i < M; ++i) {
          const double Pij = pm.P[std::size_t(i * M + j)];
          ASSERT_GT(Pij, 0);
          // w_i Phi_ij = P_ji w_i / w_j (symmetry of Phi).
          const double wphi = pm.P[std::size_t(j * M + i)];
          E += wphi;
          G += wphi * glm::dot(q.dir[std::size_t(i)], q.dir[std::size_t(j)]);
          EXPECT_NEAR(Pij / q.w[std::size_t(j)], pm.P[std::size_t(j * M + i)] / q.w[std::size_t(i)],
                      1e-9 * Pij / q.w[std::size_t(j)]);
        }
        EXPECT_NEAR(E, 1.0, 1e-10);
        EXPECT_NEAR(G, g, 1e-10);
      }
      if (g >= 0.9) {
        EXPECT_GT(pm.raw_energy_error, 0.5);  // the plain sampled matrix is far off
      }
    }
}

}  // namespace
}  // namespace vst::dom
