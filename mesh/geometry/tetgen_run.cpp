// run_tetgen(): the TetGen adapter (TetGen 1.5 library API: tetgenio in/out, tetgenbehavior
// switches, tetrahedralize()), run in a child process (isolated_call.h).
#include "mesh/geometry/tetgen_run.h"

#include <tetgen.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <type_traits>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/geometry/isolated_call.h"

namespace vst::mesh {
namespace {

static_assert(std::is_same_v<REAL, double>, "TetgenResult carries TetGen's REAL as double");

// --- The refinement callback -------------------------------------------------------------

struct RefineContext {
  const RefineTest* test = nullptr;
  double min_edge = 0;       // m, no medium refinement of tets with a shorter edge
  std::exception_ptr error;  // first exception thrown by the test
};

// TetGen's refinement hook, tetgenio::tetunsuitable, is a plain function pointer without a
// user-data argument, so the RefineTest of the current call is published through this
// pointer while tetrahedralize() runs. It is thread_local so that concurrent calls on
// different threads each see their own test; a guard resets it even when TetGen throws.
thread_local RefineContext* active_refinement = nullptr;

struct ActiveRefinementGuard {
  explicit ActiveRefinementGuard(RefineContext* c) { active_refinement = c; }
  ~ActiveRefinementGuard() { active_refinement = nullptr; }
  ActiveRefinementGuard(const ActiveRefinementGuard&) = delete;
  ActiveRefinementGuard& operator=(const ActiveRefinementGuard&) = delete;
};

double shortest_edge(const glm::dvec3 (&p)[4]) {
  double e = 1e300;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) e = std::min(e, glm::length(p[i] - p[j]));
  return e;
}

// The Debian TetGen 1.5.0 build applies its own -q bounds besides the callback (a callback
// that always declines gives the same mesh as none), and it knows which tets it must not try
// to improve (those pinned by small input angles, e.g. at a thin sign plate). Re-applying the
// radius-edge bound here forced splits of exactly those tets until TetGen inserted points so
// close that insphere_s() aborted on an assertion (the corridor with any graded medium), so
// the callback asks only the medium question, and never at or below min_edge.
bool tet_is_unsuitable(REAL* a, REAL* b, REAL* c, REAL* d, REAL* /*edge lengths*/, REAL /*area*/) {
  RefineContext& ctx = *active_refinement;
  const glm::dvec3 p[4] = {{a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]}, {d[0], d[1], d[2]}};
  const double edge = shortest_edge(p);
  if (ctx.error || edge <= ctx.min_edge) return false;
  try {
    return (*ctx.test)(p[0], p[1], p[2], p[3]);
  } catch (...) {
    ctx.error = std::current_exception();  // rethrown after TetGen returns
    return false;
  }
}

std::string tetgen_failure(int code) {
  switch (code) {
    case 1: return "TetGen ran out of memory";
    case 2: return "TetGen hit an internal error";
    case 3: return "TetGen found a self-intersection in the boundary surface";
    case 4: return "TetGen found a feature smaller than its tolerance";
    case 5: return "TetGen found two boundary facets too close to each other";
    case 10: return "TetGen rejected the boundary surface as input";
    default: return "TetGen failed with code " + std::to_string(code);
  }
}

// --- The result across the process boundary ---------------------------------------------

template <class T>
void append(std::vector<char>& out, const std::vector<T>& v) {
  // resize + memcpy rather than insert(): GCC 12 misreads the latter (-Wstringop-overflow).
  const std::uint64_t n = v.size();
  const std::size_t at = out.size();
  out.resize(at + sizeof n + n * sizeof(T));
  std::memcpy(out.data() + at, &n, sizeof n);
  if (n > 0) std::memcpy(out.data() + at + sizeof n, v.data(), n * sizeof(T));
}

template <class T>
void extract(const std::vector<char>& in, std::size_t& at, std::vector<T>& v) {
  std::uint64_t n = 0;
  require(in.size() - at >= sizeof n, "the TetGen result is complete");
  std::memcpy(&n, in.data() + at, sizeof n);
  at += sizeof n;
  require((in.size() - at) / sizeof(T) >= n, "the TetGen result is complete");
  v.resize(n);
  std::memcpy(v.data(), in.data() + at, n * sizeof(T));
  at += n * sizeof(T);
}

std::vector<char> serialise(const TetgenResult& r) {
  std::vector<char> out;
  append(out, r.points);
  append(out, r.tets);
  append(out, r.faces);
  append(out, r.face_markers);
  return out;
}

TetgenResult deserialise(const std::vector<char>& in) {
  TetgenResult r;
  std::size_t at = 0;
  extract(in, at, r.points);
  extract(in, at, r.tets);
  extract(in, at, r.faces);
  extract(in, at, r.face_markers);
  require(at == in.size() && r.faces.size() == 3 * r.face_markers.size(), "the TetGen result is consistent");
  return r;
}

// --- The call ----------------------------------------------------------------------------

// The PLC: the boundary's points, one single-triangle facet per boundary triangle.
void fill_plc(const BoundarySurface& boundary, const std::vector<int>& facet_marker, tetgenio& in) {
  const std::size_t num_triangles = boundary.triangles.size();
  in.firstnumber = 0;
  in.numberofpoints = int(boundary.points.size());
  in.pointlist = new REAL[3 * boundary.points.size()];
  for (std::size_t i = 0; i < boundary.points.size(); ++i)
    for (int a = 0; a < 3; ++a) in.pointlist[3 * i + a] = boundary.points[i][a];
  in.numberoffacets = int(num_triangles);
  in.facetlist = new tetgenio::facet[num_triangles];
  in.facetmarkerlist = new int[num_triangles];
  for (std::size_t f = 0; f < num_triangles; ++f) {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) facet.polygonlist[0].vertexlist[k] = boundary.triangles[f][k];
    in.facetmarkerlist[f] = facet_marker[f];
  }
}

}  // namespace

TetgenResult run_tetgen(const BoundarySurface& boundary, const std::vector<int>& facet_marker, const MeshSettings& s,
                        const RefineTest& refine) {
  tetgenio in;
  fill_plc(boundary, facet_marker, in);

  // Switches (TetGen manual, section 4.2): p = PLC, z = zero-based output, Q = quiet, q =
  // radius-edge ratio [/ minimum dihedral], a = maximum volume. Not M: facets of one surface
  // are merged (their common marker, tetrahedralise.cpp); but close vertices are not
  // (nomergevertex, half of what M sets): every vertex is an exact boundary point, and merging
  // one would move the geometry.
  char switches[256];
  if (s.min_dihedral > 0)
    std::snprintf(switches, sizeof switches, "pzQq%.17g/%.17ga%.17g", s.radius_edge_ratio, s.min_dihedral, s.max_tet_volume);
  else std::snprintf(switches, sizeof switches, "pzQq%.17ga%.17g", s.radius_edge_ratio, s.max_tet_volume);
  tetgenbehavior behaviour;
  if (!behaviour.parse_commandline(switches))
    throw Error(ErrorCategory::Internal, std::string("TetGen rejected switches ") + switches);
  behaviour.nomergevertex = 1;

  // TetGen 1.5.0 (Debian's libtet) keeps its internal assert()s, and on a near-degenerate
  // surface it aborts or segfaults instead of returning an error code; in a child process
  // that becomes a vst::Error naming the case instead of killing vst.
  auto run = [&]() -> std::vector<char> {
    RefineContext context{&refine, s.min_edge, nullptr};
    if (refine) in.tetunsuitable = &tet_is_unsuitable;
    tetgenio out;
    {
      ActiveRefinementGuard guard(refine ? &context : nullptr);
      try {
        tetrahedralize(&behaviour, &in, &out);
      } catch (int code) {  // TetGen's terminatetetgen() throws the exit code in library mode
        throw Error(ErrorCategory::Geometry, tetgen_failure(code) + " while tetrahedralising the boundary", s.where);
      }
    }
    if (context.error) std::rethrow_exception(context.error);
    require(out.numberofcorners == 4 && out.numberoftetrahedra > 0, "TetGen returns linear tetrahedra");
    TetgenResult r;
    r.points.assign(out.pointlist, out.pointlist + 3 * std::size_t(out.numberofpoints));
    r.tets.assign(out.tetrahedronlist, out.tetrahedronlist + 4 * std::size_t(out.numberoftetrahedra));
    r.faces.assign(out.trifacelist, out.trifacelist + 3 * std::size_t(out.numberoftrifaces));
    r.face_markers.assign(out.trifacemarkerlist, out.trifacemarkerlist + std::size_t(out.numberoftrifaces));
    return serialise(r);
  };
  // TetGen 1.5.0's quality refinement can also loop forever (repairbadtets() on some
  // near-degenerate surfaces: a 64-gon column in a remeshed room), so it runs under a time
  // limit: the case's, or 300 s plus 1 ms per expected tet (a quality mesh's mean tet is about
  // a third of the volume bound; TetGen makes 1e5 tets in ~2 s here, so this is generous).
  const double time_limit = s.tetgen_time_limit > 0
      ? s.tetgen_time_limit
      : 300.0 + 1e-3 * 3.0 * std::max(boundary.exact_volume, 0.0) / s.max_tet_volume;
  return deserialise(call_isolated(
      run, ErrorCategory::Geometry,
      "TetGen (tetrahedralising the boundary of " + (s.where.file.empty() ? std::string("the case") : s.where.file) + ", " +
          std::to_string(boundary.triangles.size()) + " triangles, switches " + switches +
          "; TetGen 1.5.0 can fail on near-degenerate facets: a coarser curved surface, another mesh.surface_edge or "
          "mesh.radius_edge_ratio may mesh)",
      time_limit));
}

}  // namespace vst::mesh
