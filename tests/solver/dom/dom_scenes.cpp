#include "tests/solver/dom/dom_scenes.h"

namespace vst::dom::testing {

Scene::Scene(const GreyBox& box) {
  mesh::testing::StructuredDomainOptions o;
  o.cells = box.cells;
  o.size = box.size;
  o.node_jitter = box.node_jitter;
  domain = mesh::testing::make_structured_domain(o);
  walker = std::make_unique<mesh::TetWalker>(domain.mesh);
  const std::size_t nt = domain.mesh.num_tets();
  std::vector<optics::PhaseFunction> phase{box.g == 0 ? optics::PhaseFunction(optics::IsotropicPhase{})
                                                      : optics::PhaseFunction(optics::HenyeyGreensteinPhase(box.g))};
  const double k[1] = {box.kappa}, s[1] = {box.sigma_s}, e[1] = {box.kappa * box.B};
  medium = direct::MediumOptics::homogeneous(nt, k, s, std::move(phase), e);
  problem.mesh = &domain.mesh;
  problem.walker = walker.get();
  problem.medium = &medium;
  problem.num_bands = 1;
  const std::size_t np = domain.mesh.patches.size();
  problem.reflectance.assign(np, box.rho);
  problem.exitance.assign(np, box.wall_exitance);
  problem.open.assign(np, 0);
}

}  // namespace vst::dom::testing
