// read_triangle_mesh(): OBJ / PLY / STL / OFF through OpenMesh, checked to be a closed,
// manifold, consistently oriented triangle surface and turned outward.
//
// OpenMesh is used as the file parser only; the checks run on a plain indexed triangle list
// because OpenMesh's importer hides the defects they look for: a face that would make an
// edge or vertex non-manifold is added with duplicated vertices (ImporterT::add_face), and
// the STL reader merges coincident corners itself while the OBJ/OFF/PLY readers do not. So
// corners at exactly the same position are merged here for every format, and then each edge
// must have exactly two faces, used once in each direction, and each vertex one fan.
//
// OpenMesh 9's readers parse every coordinate as float (even PLY "double" properties), which
// would move an imported part by up to ~1e-7 relative: a part meant to stand flush on a box at
// z = 0.1 would float 1.5 nm above it, a sliver gap TetGen cannot mesh. For the ASCII formats
// the coordinate text is therefore read again in double and each OpenMesh vertex takes the
// double whose float rounding (strtof, as OpenMesh's stream extraction does) it equals.
// Binary STL is float by definition; binary PLY keeps OpenMesh's float values.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "mesh/geometry/boundary.h"

namespace vst::mesh {
namespace {

// Double-precision points: OpenMesh's default Vec3f would round coordinates to ~1e-7
// relative before we see them.
struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  return e;
}

struct Fail {
  const GeometryFile& g;
  [[noreturn]] void operator()(const std::string& what) const {
    throw Error(ErrorCategory::InputFile, "geometry '" + g.name + "' (" + g.file.string() + "): " + what, g.where);
  }
};

// --- Checks before OpenMesh (PLY and OFF headers and bodies, OBJ faces) ---------------------
// OpenMesh trusts headers: fuzzing found a PLY whose property line was binary garbage on which
// its reader spun for over 10 s, and counts larger than the file make it allocate or loop for
// nothing. PLY and OFF files are therefore checked here first: headers with known keywords
// only and element counts no larger than the file could hold (every element takes at least
// one byte), then their bodies; OBJ face lines likewise.
struct PlyProperty {
  bool list = false;
  std::string count_type, type, name;  // count_type only for lists
};
struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<PlyProperty> properties;
};

bool is_integer_type(const std::string& t) { return t != "float" && t != "double" && t != "float32" && t != "float64"; }
bool is_unsigned_type(const std::string& t) { return t[0] == 'u'; }

// The whole of `text` as a base-10 integer in range of long long.
bool whole_number(const std::string& text, long long& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(text.c_str(), &end, 10);
  return !text.empty() && end != text.c_str() && *end == '\0' && errno != ERANGE;
}

std::size_t type_size(const std::string& t) {
  if (t == "double" || t == "float64") return 8;
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  return 4;
}

// One binary PLY value of the given type and byte order, as a double.
double binary_value(const unsigned char* b, const std::string& type, bool big_endian) {
  const std::size_t n = type_size(type);
  unsigned char le[8];
  for (std::size_t k = 0; k < n; ++k) le[k] = big_endian ? b[n - 1 - k] : b[k];
  std::uint64_t u = 0;
  for (std::size_t k = n; k-- > 0;) u = (u << 8) | le[k];
  if (!is_integer_type(type)) {
    if (n == 8) return std::bit_cast<double>(u);
    return double(std::bit_cast<float>(std::uint32_t(u)));
  }
  if (is_unsigned_type(type)) return double(u);
  const std::uint64_t sign = std::uint64_t(1) << (8 * n - 1);
  return double(std::int64_t(u ^ sign) - std::int64_t(sign));  // sign-extend
}

// The PLY body, as OpenMesh reads it (element by element; ASCII as a stream of tokens): every
// value a finite number of its property's type, every list count one the rest of the file
// could hold, vertex indices inside the vertex list. OpenMesh takes an ASCII list count of
// "-3" as 4294967293 unsigned, and a binary count of 2e9 at its word, and loops reading a
// failed stream for ever (fuzzing).
void check_ply_body(std::istream& in, bool ascii, bool big_endian, double file_size, const std::vector<PlyElement>& elements,
                    const Fail& fail) {
  long vertices = -1;
  for (const PlyElement& e : elements)
    if (e.name == "vertex") vertices = e.count;
  std::string t;      // the ASCII token last read
  double last = 0;    // the value last read
  auto shown = [&] {  // the value last read, as the message shows it
    if (ascii) return t.substr(0, 40);
    std::ostringstream os;
    os << last;
    return os.str();
  };
  // Where a value lies, for messages only (built on failure: this loop runs per value).
  const PlyElement* e = nullptr;
  const PlyProperty* p = nullptr;
  long i = 0;
  auto what = [&](const char* part = "") { return e->name + " " + std::to_string(i) + " property " + p->name + part; };
  auto value = [&](const std::string& type, const char* part = "") {
    double v = 0;
    bool ok = true;
    if (ascii) {
      if (!(in >> t)) fail("PLY file ends inside " + what(part));
      if (is_integer_type(type)) {
        long long whole = 0;
        ok = whole_number(t, whole) && !(is_unsigned_type(type) && whole < 0);
        v = double(whole);
      } else {
        char* end = nullptr;
        errno = 0;
        v = std::strtod(t.c_str(), &end);
        ok = end != t.c_str() && *end == '\0' && errno != ERANGE;
      }
    } else {
      unsigned char b[8];
      if (!in.read(reinterpret_cast<char*>(b), std::streamsize(type_size(type)))) fail("PLY file ends inside " + what(part));
      v = binary_value(b, type, big_endian);
    }
    last = v;
    if (!ok || !std::isfinite(v)) fail("PLY " + what(part) + ": '" + shown() + "' is not a " + type + " value");
    return v;
  };
  for (const PlyElement& element : elements)
    for (e = &element, i = 0; i < e->count; ++i)
      for (const PlyProperty& property : e->properties) {
        p = &property;
        if (!p->list) {
          value(p->type);
          continue;
        }
        // Every list entry takes at least one byte (two in ASCII: a digit and a separator).
        const double n = value(p->count_type, " (list count)");
        if (n < 0 || n > file_size / (ascii ? 2.0 : double(type_size(p->type))))
          fail("PLY " + what() + ": list count " + shown() + " is not one the file could hold");
        const bool indices = p->name == "vertex_indices" || p->name == "vertex_index";
        for (long k = 0; k < long(n); ++k) {
          const double v = value(p->type);
          if (indices && vertices >= 0 && (v < 0 || v >= double(vertices)))
            fail("PLY " + what() + ": vertex index " + shown() + " outside 0.." + std::to_string(vertices - 1));
        }
      }
}

// OBJ faces: OpenMesh 9 asserts (aborts the process) on a face whose corners hold no vertex
// index ("f /8": fuzzing). Every corner must start with a non-zero integer index that names a
// vertex read so far (negative: counted back from the last); text after '#' is a comment.
void check_obj_faces(std::istream& in, const Fail& fail) {
  long vertices = 0, line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    std::istringstream words(line.substr(0, line.find('#')));
    std::string key;
    if (!(words >> key)) continue;
    if (key == "v") ++vertices;
    if (key != "f") continue;
    const std::string where = "OBJ line " + std::to_string(line_number);
    int corners = 0;
    for (std::string corner; words >> corner; ++corners) {
      const std::string index = corner.substr(0, corner.find('/'));
      long long i = 0;
      if (!whole_number(index, i))
        fail(where + ": face corner '" + corner.substr(0, 40) + "' does not start with a vertex index");
      if (i == 0 || i > vertices || i < -vertices)
        fail(where + ": vertex index " + index + " names no vertex (" + std::to_string(vertices) + " read so far)");
    }
    if (corners < 3) fail(where + ": a face needs at least 3 corners");
  }
}

void check_header(const std::filesystem::path& file, const std::string& ext, const Fail& fail) {
  if (ext == ".obj") {
    std::ifstream in(file, std::ios::binary);
    check_obj_faces(in, fail);
    return;
  }
  if (ext != ".ply" && ext != ".off") return;
  std::error_code ec;
  const double size = double(std::filesystem::file_size(file, ec));
  std::ifstream in(file, std::ios::binary);
  std::string line;
  auto count_ok = [&](const std::string& token) {
    if (token.empty() || token.size() > 12 || token.find_first_not_of("0123456789") != std::string::npos) return false;
    return std::stod(token) <= size;
  };
  if (ext == ".off") {
    // ASCII OFF only: the magic alone on its line, then "vertices faces edges".
    std::getline(in, line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    static const char* const kMagic[] = {"OFF", "COFF", "NOFF", "CNOFF", "STOFF", "STNOFF", "STCOFF", "STCNOFF"};
    if (std::find(std::begin(kMagic), std::end(kMagic), line) == std::end(kMagic))
      fail("OFF header must be one of OFF, COFF, NOFF, CNOFF, STOFF alone on the first line (binary OFF is not read)");
    std::string counts;
    while (std::getline(in, counts) && (counts.empty() || counts[0] == '#')) {}
    std::istringstream words(counts);
    std::string nv, nf, ne, extra;
    words >> nv >> nf >> ne >> extra;
    if (!count_ok(nv) || !count_ok(nf) || !extra.empty())
      fail("OFF header counts are not whole numbers the file could hold");
    // The body too: OpenMesh's OFF reader loops for ever on a face line with a negative vertex
    // count (fuzzing). Vertices: 3 numbers; faces: n >= 3 indices, each in [0, vertices).
    const long vertices = std::stol(nv), faces = std::stol(nf);
    auto next_line = [&](std::string& l) {
      while (std::getline(in, l)) {
        const auto first = l.find_first_not_of(" \t\r");
        if (first != std::string::npos && l[first] != '#') return true;
      }
      return false;
    };
    for (long i = 0; i < vertices; ++i) {
      double x, y, z;
      if (!next_line(line) || !(std::istringstream(line) >> x >> y >> z))
        fail("OFF vertex " + std::to_string(i) + " is not three numbers");
    }
    for (long i = 0; i < faces; ++i) {
      if (!next_line(line)) fail("OFF file ends before face " + std::to_string(i));
      std::istringstream face(line);
      long n = 0;
      if (!(face >> n) || n < 3 || n > vertices)
        fail("OFF face " + std::to_string(i) + " does not start with a vertex count in 3.." + nv);
      for (long k = 0; k < n; ++k) {
        long v = -1;
        if (!(face >> v) || v < 0 || v >= vertices)
          fail("OFF face " + std::to_string(i) + " has a vertex index outside 0.." + std::to_string(vertices - 1));
      }
    }
    return;
  }
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) fail("PLY file without the 'ply' magic line");
  std::vector<PlyElement> elements;
  bool ascii = false, big_endian = false;
  for (int n = 0; n < 10000 && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string t; words >> t;) w.push_back(t);
    const std::string key = w.empty() ? std::string() : w[0];
    const std::string where = "PLY header line " + std::to_string(n + 2);
    if (key == "end_header" && w.size() == 1) {
      check_ply_body(in, ascii, big_endian, size, elements, fail);
      return;
    }
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian") ||
          w[2] != "1.0")
        fail(where + ": expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      ascii = w[1] == "ascii";
      big_endian = w[1] == "binary_big_endian";
    } else if (key == "element") {
      if (w.size() != 3 || !count_ok(w[2])) fail(where + ": an element needs a name and a count the file could hold");
      elements.push_back({w[1], std::stol(w[2]), {}});
    } else if (key == "property") {
      // The PLY scalar types only: OpenMesh spins and allocates gigabytes on a list whose type
      // is garbage (fuzzing: 'property list uchar i\xff..\x89nt vertex_indices').
      static const char* const kTypes[] = {"char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
                                           "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
      auto is_type = [](const std::string& t) {
        return std::find(std::begin(kTypes), std::end(kTypes), t) != std::end(kTypes);
      };
      const bool scalar = w.size() == 3 && is_type(w[1]);
      const bool list = w.size() == 5 && w[1] == "list" && is_type(w[2]) && is_type(w[3]);
      if (!scalar && !list)
        fail(where + ": malformed property (expected 'property TYPE NAME' or 'property list TYPE TYPE NAME')");
      if (elements.empty()) fail(where + ": a property before any element");
      elements.back().properties.push_back({list, list ? w[2] : std::string(), w[w.size() - 2], w.back()});
    } else {
      fail(where + " is not a PLY header keyword");
    }
  }
  fail("PLY header without end_header");
}

// --- Double-precision coordinates of ASCII files ----------------------------------------

using FloatKey = std::array<float, 3>;

struct PreciseCoordinates {
  std::map<FloatKey, glm::dvec3> by_float;
  std::set<FloatKey> ambiguous;  // two different doubles round to the same float triple

  void add(const std::string& x, const std::string& y, const std::string& z) {
    const FloatKey key{std::strtof(x.c_str(), nullptr), std::strtof(y.c_str(), nullptr), std::strtof(z.c_str(), nullptr)};
    const glm::dvec3 value(std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
                           std::strtod(z.c_str(), nullptr));
    const auto [it, created] = by_float.try_emplace(key, value);
    if (!created && it->second != value) ambiguous.insert(key);
  }
  glm::dvec3 refine(const OpenMesh::Vec3d& p) const {
    const FloatKey key{float(p[0]), float(p[1]), float(p[2])};
    const auto it = by_float.find(key);
    return (it == by_float.end() || ambiguous.count(key)) ? glm::dvec3(p[0], p[1], p[2]) : it->second;
  }
};

std::vector<std::string> tokens_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> t;
  for (std::string w; in >> w;) t.push_back(w);
  return t;
}

PreciseCoordinates read_ascii_coordinates(const std::filesystem::path& file, const std::string& ext) {
  PreciseCoordinates c;
  std::ifstream in(file, std::ios::binary);
  std::string line;
  auto add_first_three = [&](const std::vector<std::string>& t, std::size_t from) {
    if (t.size() >= from + 3) c.add(t[from], t[from + 1], t[from + 2]);
  };
  if (ext == ".obj" || ext == ".stl") {
    // OBJ "v x y z [w]"; ASCII STL "vertex x y z". Other lines are ignored.
    const std::string tag = ext == ".obj" ? "v" : "vertex";
    while (std::getline(in, line)) {
      const auto t = tokens_of(line);
      if (!t.empty() && t[0] == tag) add_first_three(t, 1);
    }
  } else if (ext == ".off") {
    // "[C][N]OFF" header, then "vertices faces edges", then one vertex per line.
    std::vector<std::string> t;
    auto next_data_line = [&]() {
      while (std::getline(in, line)) {
        t = tokens_of(line.substr(0, line.find('#')));
        if (!t.empty()) return true;
      }
      return false;
    };
    if (!next_data_line() || t[0].size() < 3 || t[0].substr(t[0].size() - 3) != "OFF") return c;
    t.erase(t.begin());
    if (t.empty() && !next_data_line()) return c;
    const long vertices = std::strtol(t[0].c_str(), nullptr, 10);
    for (long v = 0; v < vertices && next_data_line(); ++v) add_first_three(t, 0);
  } else if (ext == ".ply") {
    // ASCII PLY whose first element is the vertex list with scalar properties.
    std::vector<std::string> properties;
    long vertices = -1;
    bool ascii = false, vertex_first = false;
    while (std::getline(in, line)) {
      const auto t = tokens_of(line);
      if (t.empty()) continue;
      if (t[0] == "format") ascii = t.size() > 1 && t[1] == "ascii";
      if (t[0] == "element") {
        if (vertices < 0 && t.size() > 2 && t[1] == "vertex")
          vertex_first = true, vertices = std::strtol(t[2].c_str(), nullptr, 10);
        else if (vertices < 0) return c;
        else vertex_first = false;
      }
      if (t[0] == "property" && vertex_first)
        properties.push_back(t.size() > 2 && t[1] != "list" ? t.back() : std::string());
      if (t[0] == "end_header") break;
    }
    const auto at = [&](const char* name) {
      return std::find(properties.begin(), properties.end(), name) - properties.begin();
    };
    const auto ix = std::size_t(at("x")), iy = std::size_t(at("y")), iz = std::size_t(at("z"));
    if (!ascii || ix >= properties.size() || iy >= properties.size() || iz >= properties.size()) return c;
    for (long v = 0; v < vertices && std::getline(in, line); ++v) {
      const auto t = tokens_of(line);
      if (t.size() >= properties.size()) c.add(t[ix], t[iy], t[iz]);
    }
  }
  return c;
}

// --- Topology checks ----------------------------------------------------------------------

std::uint64_t edge_key(std::int32_t a, std::int32_t b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); }

// Each vertex's incident faces must form one fan: faces around the vertex joined through
// the edges at that vertex. Two fans are two sheets touching in a point.
bool vertex_fans_are_single(std::size_t num_points, const std::vector<std::array<std::int32_t, 3>>& tris,
                            const std::unordered_map<std::uint64_t, std::int32_t>& face_of_directed_edge) {
  std::vector<std::vector<std::int32_t>> faces_at(num_points);
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (auto v : tris[f]) faces_at[v].push_back(std::int32_t(f));
  std::vector<std::int32_t> parent;
  for (std::size_t v = 0; v < num_points; ++v) {
    const auto& fs = faces_at[v];
    if (fs.empty()) continue;
    parent.resize(fs.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](std::int32_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    auto local = [&](std::int32_t f) { return std::int32_t(std::find(fs.begin(), fs.end(), f) - fs.begin()); };
    for (std::size_t i = 0; i < fs.size(); ++i) {
      const auto& t = tris[fs[i]];
      const int at = int(std::find(t.begin(), t.end(), std::int32_t(v)) - t.begin());
      const std::int32_t next = t[(at + 1) % 3];  // the edge v -> next is shared with the twin face
      const auto twin = face_of_directed_edge.find(edge_key(next, std::int32_t(v)));
      if (twin != face_of_directed_edge.end()) parent[find(std::int32_t(i))] = find(local(twin->second));
    }
    const std::int32_t root = find(0);
    for (std::size_t i = 1; i < fs.size(); ++i)
      if (find(std::int32_t(i)) != root) return false;
  }
  return true;
}

}  // namespace

void read_triangle_mesh(const GeometryFile& g, std::vector<glm::dvec3>& points,
                        std::vector<std::array<std::int32_t, 3>>& triangles) {
  const Fail fail{g};
  const std::string ext = lower_extension(g.file);
  if (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".off")
    fail("unsupported format '" + ext + "' (OBJ, PLY, STL or OFF)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(g.file, ec)) fail("file not found");
  if (!(g.scale > 0) || !std::isfinite(g.scale)) fail("scale must be a positive number");

  // Step 1: parse. OpenMesh writes its reasons to its own error stream (stderr); capturing
  // them would mean reconnecting that process-wide stream, which is not thread-safe and
  // leaks in OpenMesh 9 (mostream::disconnect does not free its target).
  check_header(g.file, ext, fail);
  PolyMesh mesh;
  if (!OpenMesh::IO::read_mesh(mesh, g.file.string())) fail("cannot be read as " + ext.substr(1) + " by OpenMesh");
  if (mesh.n_faces() == 0) fail("contains no faces");

  // Step 2: indexed triangles in double precision, corners at identical positions merged.
  const PreciseCoordinates precise = read_ascii_coordinates(g.file, ext);
  std::map<std::array<double, 3>, std::int32_t> index_of_position;
  std::vector<std::int32_t> index_of_vertex(mesh.n_vertices(), -1);
  points.clear();
  for (const auto vh : mesh.vertices()) {
    const glm::dvec3 p = precise.refine(mesh.point(vh));
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) fail("has a non-finite coordinate");
    const auto [it, created] = index_of_position.try_emplace({p.x, p.y, p.z}, std::int32_t(points.size()));
    if (created) points.push_back(g.scale * p + g.translate);
    index_of_vertex[vh.idx()] = it->second;
  }
  triangles.clear();
  for (const auto fh : mesh.faces()) {
    std::array<std::int32_t, 3> t{};
    int n = 0;
    for (const auto vh : mesh.fv_range(fh)) {
      if (n < 3) t[n] = index_of_vertex[vh.idx()];
      ++n;
    }
    if (n != 3) fail("is not a triangle mesh (face " + std::to_string(fh.idx()) + " has " + std::to_string(n) + " corners)");
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) fail("has a degenerate face " + std::to_string(fh.idx()));
    triangles.push_back(t);
  }

  // Step 3: closed, manifold and consistently oriented.
  std::unordered_map<std::uint64_t, std::int32_t> face_of_directed_edge;
  face_of_directed_edge.reserve(3 * triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      const auto a = triangles[f][i], b = triangles[f][(i + 1) % 3];
      if (!face_of_directed_edge.try_emplace(edge_key(a, b), std::int32_t(f)).second)
        fail("is not a manifold, consistently oriented surface (edge " + std::to_string(a) + "-" + std::to_string(b) +
             " is used twice in the same direction)");
    }
  std::size_t open_edges = 0;
  for (const auto& [key, f] : face_of_directed_edge)
    if (!face_of_directed_edge.count((key << 32) | (key >> 32))) ++open_edges;
  if (open_edges > 0) fail("is not closed (" + std::to_string(open_edges) + " boundary edges)");
  if (!vertex_fans_are_single(points.size(), triangles, face_of_directed_edge))
    fail("is not a manifold surface (sheets touch at a vertex)");

  // Step 4: outward orientation, per closed component (a file may hold several solids).
  std::vector<std::int32_t> component(triangles.size(), -1);
  std::int32_t components = 0;
  for (std::size_t seed = 0; seed < triangles.size(); ++seed) {
    if (component[seed] >= 0) continue;
    std::vector<std::int32_t> stack{std::int32_t(seed)};
    component[seed] = components;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        const auto twin = face_of_directed_edge.at(edge_key(triangles[f][(i + 1) % 3], triangles[f][i]));
        if (component[twin] < 0) {
          component[twin] = components;
          stack.push_back(twin);
        }
      }
    }
    ++components;
  }
  std::vector<double> six_volume(components, 0.0);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const glm::dvec3 &a = points[triangles[f][0]], &b = points[triangles[f][1]], &c = points[triangles[f][2]];
    six_volume[component[f]] +=
        a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
  }
  for (std::int32_t k = 0; k < components; ++k)
    if (six_volume[k] == 0) fail("encloses no volume");
  for (std::size_t f = 0; f < triangles.size(); ++f)
    if (six_volume[component[f]] < 0) std::swap(triangles[f][1], triangles[f][2]);
}

}  // namespace vst::mesh
