#include "solver/dom/sweep.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::dom {

SweepGeometry::SweepGeometry(const mesh::TetMesh& m) : mesh(m) {
  const std::size_t nt = m.num_tets();
  area.resize(nt);
  volume.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    volume[t] = m.tet_volume(t);
    for (int f = 0; f < 4; ++f) {
      const auto v = m.tet_face(t, f);
      // Outward (right-hand rule of tet_face), |A| = face area.
      area[t][std::size_t(f)] = 0.5 *
          glm::cross(m.points[std::size_t(v[1])] - m.points[std::size_t(v[0])],
                     m.points[std::size_t(v[2])] - m.points[std::size_t(v[0])]);
    }
  }
  // Shared faces: the lower-index tet's vector, negated, on the other side, so the flux leaving
  // one cell is bit-for-bit the flux entering its neighbour (exact conservation).
  for (std::size_t t = 0; t < nt; ++t)
    for (int f = 0; f < 4; ++f) {
      const std::int32_t u = m.neighbors[t][std::size_t(f)];
      if (u < 0 || std::size_t(u) < t) continue;
      for (int h = 0; h < 4; ++h)
        if (m.neighbors[std::size_t(u)][std::size_t(h)] == std::int32_t(t))
          area[std::size_t(u)][std::size_t(h)] = -area[t][std::size_t(f)];
    }
  const std::size_t nb = m.boundary_faces.size();
  area_norm.resize(nb);
  boundary_normal.resize(nb);
  for (std::size_t t = 0; t < nt; ++t)
    for (int f = 0; f < 4; ++f) {
      const std::int32_t u = m.neighbors[t][std::size_t(f)];
      if (u >= 0) continue;
      const std::size_t b = std::size_t(-1 - u);
      area_norm[b] = glm::length(area[t][std::size_t(f)]);
      boundary_normal[b] = area[t][std::size_t(f)] / std::max(area_norm[b], 1e-300);
    }
}

SweepOrder sweep_order(const SweepGeometry& g, const glm::dvec3& s) {
  const auto& m = g.mesh;
  const std::size_t nt = g.num_tets();
  std::vector<std::int32_t> pending(nt, 0);  // unresolved interior inflow faces
  for (std::size_t t = 0; t < nt; ++t)
    for (int f = 0; f < 4; ++f)
      if (m.neighbors[t][std::size_t(f)] >= 0 && face_flux(s, g.area[t][std::size_t(f)]) < 0) ++pending[t];
  SweepOrder o;
  o.order.reserve(nt);
  std::vector<char> done(nt, 0);
  std::deque<std::int32_t> ready;
  for (std::size_t t = 0; t < nt; ++t)
    if (pending[t] == 0) ready.push_back(std::int32_t(t));
  std::size_t scan_from = 0;
  while (o.order.size() < nt) {
    if (ready.empty()) {
      // A cycle: take the unprocessed cell with the fewest unresolved inflow faces and lag them.
      std::int32_t best = -1;
      for (std::size_t t = scan_from; t < nt; ++t)
        if (!done[t] && (best < 0 || pending[t] < pending[std::size_t(best)])) best = std::int32_t(t);
      require(best >= 0, "sweep_order: no cell left to break a cycle");
      for (int f = 0; f < 4; ++f) {
        const std::int32_t u = m.neighbors[std::size_t(best)][std::size_t(f)];
        if (u >= 0 && !done[std::size_t(u)] && face_flux(s, g.area[std::size_t(best)][std::size_t(f)]) < 0)
          o.lagged.push_back({std::int32_t(o.order.size()), best, f});
      }
      pending[std::size_t(best)] = 0;
      ready.push_back(best);
    }
    const std::int32_t t = ready.front();
    ready.pop_front();
    if (done[std::size_t(t)]) continue;
    done[std::size_t(t)] = 1;
    o.order.push_back(t);
    while (scan_from < nt && done[scan_from]) ++scan_from;
    for (int f = 0; f < 4; ++f) {
      const std::int32_t u = m.neighbors[std::size_t(t)][std::size_t(f)];
      if (u < 0 || done[std::size_t(u)] || face_flux(s, g.area[std::size_t(t)][std::size_t(f)]) <= 0) continue;
      if (--pending[std::size_t(u)] == 0) ready.push_back(u);
    }
  }
  return o;
}

namespace {
// (1 - e^-tau) / tau and (1 - (1 - e^-tau) / tau) / tau, by series below 1e-3.
inline void exp_factors(double tau, double& f1, double& f2) {
  if (tau < 1e-3) {
    f1 = 1 - tau / 2 + tau * tau / 6 - tau * tau * tau / 24;
    f2 = 0.5 - tau / 6 + tau * tau / 24 - tau * tau * tau / 120;
  } else {
    f1 = -std::expm1(-tau) / tau;
    f2 = (1 - f1) / tau;
  }
}
}  // namespace

std::size_t sweep_direction(const SweepGeometry& g, const SweepOrder& o, Scheme scheme, const glm::dvec3& s,
                            const double* source, const double* beta, const double* boundary_in, const double* lag_in,
                            double* cell, double* face, double* boundary_out, double* lag_out) {
  const auto& nb = g.mesh.neighbors;
  std::size_t next_lag = 0;
  const std::size_t n = o.order.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t t = std::size_t(o.order[i]);
    // Step 1: inflow sum and projected area from the four faces.
    double a[4], in_sum = 0, A_p = 0;
    char lagged[4] = {0, 0, 0, 0};
    while (next_lag < o.lagged.size() && std::size_t(o.lagged[next_lag].position) == i) {
      lagged[o.lagged[next_lag].face] = 1;
      in_sum += -face_flux(s, g.area[t][std::size_t(o.lagged[next_lag].face)]) * lag_in[next_lag];
      ++next_lag;
    }
    for (int f = 0; f < 4; ++f) {
      a[f] = face_flux(s, g.area[t][std::size_t(f)]);
      if (a[f] > 0) {
        A_p += a[f];
      } else if (a[f] < 0 && !lagged[f]) {
        const std::int32_t u = nb[t][std::size_t(f)];
        in_sum += -a[f] * (u >= 0 ? face[std::size_t(u)] : boundary_in[std::size_t(-1 - u)]);
      }
    }
    // Step 2: the cell balance.
    const double V = g.volume[t], S = source[t], bt = beta[t];
    double LP, Lout;
    if (A_p <= 0) {  // no flux through any face (degenerate cell): local equilibrium
      LP = Lout = bt > 0 ? S / bt : 0.0;
    } else if (scheme == Scheme::Step) {
      LP = Lout = (S * V + in_sum) / (bt * V + A_p);
    } else {
      const double Lin = in_sum / A_p, l = V / A_p, tau = bt * l;
      double f1, f2;
      exp_factors(tau, f1, f2);
      Lout = Lin * (1 - tau * f1) + S * l * f1;
      LP = Lin * f1 + S * l * f2;
    }
    cell[t] = LP;
    face[t] = Lout;
    // Step 3: outflow at the boundary.
    for (int f = 0; f < 4; ++f)
      if (a[f] > 0 && nb[t][std::size_t(f)] < 0) boundary_out[std::size_t(-1 - nb[t][std::size_t(f)])] = Lout;
  }
  // Step 4: the lagged faces' upwind values of this sweep.
  for (std::size_t k = 0; k < o.lagged.size(); ++k) {
    const auto& L = o.lagged[k];
    lag_out[k] = face[std::size_t(nb[std::size_t(L.tet)][std::size_t(L.face)])];
  }
  return n;
}

}  // namespace vst::dom
