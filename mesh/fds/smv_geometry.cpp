// .smv geometry keywords: GRID, PDIM, TRNX/Y/Z, OBST, VENT, SURFACE (layouts in smv.h).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "mesh/fds/smv_sections.h"

namespace vst::mesh::fds::detail {
namespace {

Mesh& current_mesh(SmvLines& in, SmvCase& c, const char* keyword) {
  if (c.meshes.empty()) in.fail(std::string(keyword) + " appears before any GRID");
  return c.meshes.back();
}

int axis_cells(const Mesh& m, int axis) { return axis == 0 ? m.ibar : axis == 1 ? m.jbar : m.kbar; }

// An index range "a b" along `axis`: 0 <= a <= b <= cells.
void check_range(SmvLines& in, const Mesh& m, const std::array<int, 6>& ijk, const std::string& what) {
  for (int a = 0; a < 3; ++a)
    if (ijk[2 * a] < 0 || ijk[2 * a] > ijk[2 * a + 1] || ijk[2 * a + 1] > axis_cells(m, a))
      in.fail(what + " index range " + std::to_string(ijk[2 * a]) + ".." + std::to_string(ijk[2 * a + 1]) +
              " lies outside mesh " + std::to_string(m.number) + "'s 0.." + std::to_string(axis_cells(m, a)));
}

std::array<int, 6> six_ints(SmvLines& in, const std::vector<std::string>& t, const std::string& what) {
  std::array<int, 6> v{};
  for (int a = 0; a < 6; ++a) v[a] = to_int(in, t[a], what);
  return v;
}

Box six_floats(SmvLines& in, const std::vector<std::string>& t, const std::string& what) {
  Box b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = to_double(in, t[2 * a], what);
    b.hi[a] = to_double(in, t[2 * a + 1], what);
  }
  return b;
}

Box exact_bounds(const Mesh& m, const std::array<int, 6>& ijk) {
  return {{m.x[ijk[0]], m.y[ijk[2]], m.z[ijk[4]]}, {m.x[ijk[1]], m.y[ijk[3]], m.z[ijk[5]]}};
}

}  // namespace

void parse_grid(SmvLines& in, const std::string& head, SmvCase& c) {
  Mesh m;
  m.id = trim(head.substr(4));
  m.number = int(c.meshes.size()) + 1;
  // IBAR JBAR KBAR, then 6 neighbour numbers (FDS >= 6.10) or one 0 (6.9): read 3, ignore the rest.
  const auto t = tokens(before_comment(in.next("GRID's IBAR JBAR KBAR line")));
  if (t.size() < 3) in.fail("GRID line needs IBAR JBAR KBAR");
  m.ibar = to_int(in, t[0], "GRID IBAR");
  m.jbar = to_int(in, t[1], "GRID JBAR");
  m.kbar = to_int(in, t[2], "GRID KBAR");
  if (m.ibar < 1 || m.jbar < 1 || m.kbar < 1 || m.ibar > (1 << 20) || m.jbar > (1 << 20) || m.kbar > (1 << 20))
    in.fail("GRID cell counts must be between 1 and 2^20");
  c.meshes.push_back(std::move(m));
}

void parse_pdim(SmvLines& in, SmvCase& c) {
  Mesh& m = current_mesh(in, c, "PDIM");
  const auto v = numbers(in, 6, "PDIM line");
  m.pdim = {{v[0], v[2], v[4]}, {v[1], v[3], v[5]}};
  for (int a = 0; a < 3; ++a)
    if (!(m.pdim.hi[a] > m.pdim.lo[a])) in.fail("PDIM bounds are not increasing");
}

void parse_trn(SmvLines& in, int axis, SmvCase& c) {
  const char* name = axis == 0 ? "TRNX" : axis == 1 ? "TRNY" : "TRNZ";
  Mesh& m = current_mesh(in, c, name);
  const auto noc = numbers(in, 1, std::string(name) + " control-point count");
  if (noc[0] < 0 || noc[0] > 1e6 || noc[0] != std::floor(noc[0]))
    in.fail(std::string(name) + " control-point count is not a count");
  for (int k = 0; k < int(noc[0]); ++k) numbers(in, 3, std::string(name) + " control point (ideriv cc pc)");
  std::vector<double>& nodes = axis == 0 ? m.x : axis == 1 ? m.y : m.z;
  nodes.clear();
  const int n = axis_cells(m, axis);
  for (int i = 0; i <= n; ++i) {
    const auto v = numbers(in, 2, std::string(name) + " node line (i x)");
    // The index is echoed as read (%g): it may be any finite double, far outside int.
    if (v[0] != i) in.fail(fmt::format("{} node index {:g}, expected {}", name, v[0], i));
    if (!nodes.empty() && !(v[1] > nodes.back())) in.fail(std::string(name) + " node coordinates do not increase");
    nodes.push_back(v[1]);
  }
}

void parse_obst(SmvLines& in, SmvCase& c) {
  Mesh& m = current_mesh(in, c, "OBST");
  const auto count = numbers(in, 1, "OBST count");
  if (count[0] < 0 || count[0] > 1e7) in.fail("OBST count out of range");
  const int n = int(count[0]);
  std::vector<Obstruction> obs(static_cast<std::size_t>(n));
  for (auto& o : obs) {
    const std::string& line = in.next("OBST float line");
    const auto t = tokens(before_comment(line));
    if (t.size() != 13 && t.size() != 16) in.fail("OBST float line needs XB, ordinal, 6 surface indices [, texture origin]");
    o.input_bounds = six_floats(in, t, "OBST XB");
    o.ordinal = to_int(in, t[6], "OBST ordinal");
    for (int f = 0; f < 6; ++f) o.surface_index[f] = to_int(in, t[7 + f], "OBST surface index");
    o.id = after_comment(line);
    o.mesh = m.number;
  }
  for (auto& o : obs) {
    const auto t = tokens(before_comment(in.next("OBST index line")));
    if (t.size() != 8 && t.size() != 12) in.fail("OBST index line needs i1 i2 j1 j2 k1 k2 colour blocktype [r g b a]");
    o.ijk = six_ints(in, t, "OBST indices");
    check_range(in, m, o.ijk, "OBST");
  }
  m.obstructions.insert(m.obstructions.end(), obs.begin(), obs.end());
}

void parse_vent(SmvLines& in, SmvCase& c) {
  Mesh& m = current_mesh(in, c, "VENT");
  const auto head = numbers(in, 2, "VENT count line (NV NDUMMY)");
  if (head[0] < 0 || head[1] < 0 || head[1] > head[0] || head[0] > 1e7) in.fail("VENT counts out of range");
  const int n = int(head[0]), dummies = int(head[1]);
  std::vector<Vent> vents(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const auto t = tokens(before_comment(in.next("VENT float line")));
    if (t.size() != 8 && t.size() != 11) in.fail("VENT float line needs XB, ordinal, surface index [, texture origin]");
    vents[v].input_bounds = six_floats(in, t, "VENT XB");
    vents[v].ordinal = to_int(in, t[6], "VENT ordinal");
    vents[v].surface_index = to_int(in, t[7], "VENT surface index");
    vents[v].mesh = m.number;
    vents[v].exterior_patch = v >= n - dummies;
  }
  for (auto& vent : vents) {
    const std::string& line = in.next("VENT index line");
    const auto t = tokens(before_comment(line));
    if (t.size() != 8 && t.size() != 12) in.fail("VENT index line needs i1 i2 j1 j2 k1 k2 colour type [r g b a]");
    vent.ijk = six_ints(in, t, "VENT indices");
    check_range(in, m, vent.ijk, "VENT");
    const std::string ior = after_comment(line);
    if (!ior.empty()) {
      vent.ior = to_int(in, ior, "VENT IOR");
      if (vent.ior == 0 || std::abs(vent.ior) > 3) in.fail("VENT IOR must be ±1, ±2 or ±3");
    }
  }
  m.vents.insert(m.vents.end(), vents.begin(), vents.end());
}

void parse_surface(SmvLines& in, SmvCase& c) {
  Surface s;
  s.id = trim(in.next("SURFACE id"));
  numbers(in, 2, "SURFACE temperature/emissivity line");
  numbers(in, 7, "SURFACE type/texture/colour line");
  in.next("SURFACE texture file");
  c.surfaces.push_back(std::move(s));
}

void finish_geometry(const SmvLines& in, SmvCase& c) {
  auto surface_id = [&](int index, const std::string& what) {
    if (index < 0 || index >= int(c.surfaces.size()))
      in.fail_at(what + " surface index " + std::to_string(index) + " is not in the SURFACE list of " +
                     std::to_string(c.surfaces.size()),
                 0);
    return c.surfaces[std::size_t(index)].id;
  };
  for (Mesh& m : c.meshes) {
    if (m.x.size() != std::size_t(m.ibar) + 1 || m.y.size() != std::size_t(m.jbar) + 1 ||
        m.z.size() != std::size_t(m.kbar) + 1)
      in.fail_at("mesh " + std::to_string(m.number) + " (" + m.id + ") lacks its TRNX/TRNY/TRNZ node coordinates", 0);
    for (Obstruction& o : m.obstructions) {
      o.bounds = exact_bounds(m, o.ijk);
      for (int f = 0; f < 6; ++f) o.surface_id[f] = surface_id(o.surface_index[f], "OBST " + o.id);
    }
    for (Vent& v : m.vents) {
      v.bounds = exact_bounds(m, v.ijk);
      v.surface_id = surface_id(v.surface_index, "VENT " + std::to_string(v.ordinal));
      v.open = v.surface_id == "OPEN";
    }
  }
  // A vent on a mesh's outer face that another mesh covers lies between meshes, not on the
  // domain boundary. Tolerance: the TRN coordinates are printed to 1e-5 m.
  constexpr double eps = 1e-6;
  for (Mesh& m : c.meshes)
    for (Vent& v : m.vents) {
      const int axis = v.ijk[0] == v.ijk[1] ? 0 : v.ijk[2] == v.ijk[3] ? 1 : v.ijk[4] == v.ijk[5] ? 2 : -1;
      if (axis < 0) continue;
      const int n = axis_cells(m, axis);
      if (v.ijk[2 * axis] != 0 && v.ijk[2 * axis] != n) continue;  // not on the mesh's outer face
      for (const Mesh& other : c.meshes) {
        if (&other == &m) continue;
        const Box ob = other.bounds();
        bool inside = true;
        for (int a = 0; a < 3; ++a) {
          if (a == axis)
            inside = inside && v.bounds.lo[a] > ob.lo[a] - eps && v.bounds.lo[a] < ob.hi[a] + eps &&
                // the plane must be interior to, or a face shared with, the other mesh
                (std::abs(v.bounds.lo[a] - ob.lo[a]) < eps || std::abs(v.bounds.lo[a] - ob.hi[a]) < eps ||
                 (v.bounds.lo[a] > ob.lo[a] && v.bounds.lo[a] < ob.hi[a]));
          else inside = inside && v.bounds.lo[a] > ob.lo[a] - eps && v.bounds.hi[a] < ob.hi[a] + eps;
        }
        if (inside) v.faces_other_mesh = true;
      }
    }
}

}  // namespace vst::mesh::fds::detail
