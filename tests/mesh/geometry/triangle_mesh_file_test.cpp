// read_triangle_mesh() and triangle-mesh geometry in build_boundary(): tiny OBJ/OFF/STL/PLY
// files written here, imported as obstructions or enclosures; broken files rejected with an
// error naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <random>

#include "mesh/geometry/tetrahedralise.h"
#include "tests/mesh/geometry/geometry_test_cases.h"

namespace vst::mesh {
namespace {

namespace fs = std::filesystem;
using test::room;

// Unit cube [0,1]^3, outward, and a tetrahedron with volume 1/6.
const std::vector<glm::dvec3> kCubePoints = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                             {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
const std::vector<std::array<int, 3>> kCubeTriangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                                                        {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
const std::vector<glm::dvec3> kTetPoints = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<std::array<int, 3>> kTetTriangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

class TriangleMeshFile : public ::testing::Test {
protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("vst_geometry_test_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  static std::string obj(const std::vector<glm::dvec3>& p, const std::vector<std::array<int, 3>>& t) {
    std::ostringstream s;
    s.precision(17);
    for (const auto& v : p) s << "v " << v.x << ' ' << v.y << ' ' << v.z << '\n';
    for (const auto& f : t) s << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
    return s.str();
  }
  static std::string off(const std::vector<glm::dvec3>& p, const std::vector<std::array<int, 3>>& t) {
    std::ostringstream s;
    s.precision(17);
    s << "OFF\n" << p.size() << ' ' << t.size() << " 0\n";
    for (const auto& v : p) s << v.x << ' ' << v.y << ' ' << v.z << '\n';
    for (const auto& f : t) s << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    return s.str();
  }
  static std::string ply(const std::vector<glm::dvec3>& p, const std::vector<std::array<int, 3>>& t) {
    std::ostringstream s;
    s.precision(17);
    s << "ply\nformat ascii 1.0\nelement vertex " << p.size()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << t.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : p) s << v.x << ' ' << v.y << ' ' << v.z << '\n';
    for (const auto& f : t) s << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    return s.str();
  }
  // ASCII STL: every triangle repeats its corners, as STL does.
  static std::string stl(const std::vector<glm::dvec3>& p, const std::vector<std::array<int, 3>>& t) {
    std::ostringstream s;
    s.precision(17);
    s << "solid test\n";
    for (const auto& f : t) {
      const glm::dvec3 n = glm::normalize(glm::cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]));
      s << " facet normal " << n.x << ' ' << n.y << ' ' << n.z << "\n  outer loop\n";
      for (auto v : f) s << "   vertex " << p[v].x << ' ' << p[v].y << ' ' << p[v].z << '\n';
      s << "  endloop\n endfacet\n";
    }
    s << "endsolid test\n";
    return s.str();
  }
  static std::string binary_stl(const std::vector<glm::dvec3>& p, const std::vector<std::array<int, 3>>& t) {
    std::string s(80, ' ');
    auto put = [&](const void* data, std::size_t n) { s.append(static_cast<const char*>(data), n); };
    const std::uint32_t count = std::uint32_t(t.size());
    put(&count, 4);
    for (const auto& f : t) {
      float v[12] = {0, 0, 0};
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a) v[3 + 3 * k + a] = float(p[f[k]][a]);
      put(v, sizeof v);
      const std::uint16_t attributes = 0;
      put(&attributes, 2);
    }
    return s;
  }

  GeometryFile geometry(const fs::path& file, double scale = 1, glm::dvec3 translate = glm::dvec3(0)) const {
    GeometryFile g;
    g.name = "PART";
    g.file = file;
    g.material = "steel";
    g.scale = scale;
    g.translate = translate;
    g.where.file = "case.toml";
    g.where.line = 30;
    return g;
  }

  fs::path dir_;
};

std::vector<std::array<int, 3>> reversed(std::vector<std::array<int, 3>> t) {
  for (auto& f : t) std::swap(f[1], f[2]);
  return t;
}

TEST_F(TriangleMeshFile, EveryFormatReadsAClosedCube) {
  const std::vector<std::pair<std::string, std::string>> files = {
      {"cube.obj", obj(kCubePoints, kCubeTriangles)},          {"cube.off", off(kCubePoints, kCubeTriangles)},
      {"cube.ply", ply(kCubePoints, kCubeTriangles)},          {"cube.stl", stl(kCubePoints, kCubeTriangles)},
      {"binary.stl", binary_stl(kCubePoints, kCubeTriangles)}, {"CUBE.OBJ", obj(kCubePoints, kCubeTriangles)}};
  for (const auto& [name, text] : files) {
    std::vector<glm::dvec3> points;
    std::vector<std::array<std::int32_t, 3>> triangles;
    read_triangle_mesh(geometry(write(name, text), 0.5, {2, 3, 4}), points, triangles);
    EXPECT_EQ(points.size(), 8u) << name;  // STL corners merged
    EXPECT_EQ(triangles.size(), 12u) << name;
    test::expect_closed_and_oriented(triangles);
    EXPECT_DOUBLE_EQ(test::divergence_volume(points, triangles), 0.125) << name;
    for (const auto& p : points) {
      EXPECT_TRUE(p.x == 2 || p.x == 2.5) << name;
      EXPECT_TRUE(p.z == 4 || p.z == 4.5) << name;
    }
  }
}

TEST_F(TriangleMeshFile, AsciiCoordinatesKeepDoublePrecision) {
  // OpenMesh parses coordinates as float; the reader restores the file's doubles.
  std::vector<glm::dvec3> p = kTetPoints;
  for (auto& v : p) v = 0.1 * v + glm::dvec3(0.3, 0.7, 0.11);
  const std::vector<std::pair<std::string, std::string>> files = {{"tet.obj", obj(p, kTetTriangles)},
                                                                  {"tet.off", off(p, kTetTriangles)},
                                                                  {"tet.ply", ply(p, kTetTriangles)},
                                                                  {"tet.stl", stl(p, kTetTriangles)}};
  for (const auto& [name, text] : files) {
    std::vector<glm::dvec3> points;
    std::vector<std::array<std::int32_t, 3>> triangles;
    read_triangle_mesh(geometry(write(name, text)), points, triangles);
    ASSERT_EQ(points.size(), 4u) << name;
    for (const auto& q : points) {
      const bool is_input = std::find(p.begin(), p.end(), q) != p.end();
      EXPECT_TRUE(is_input) << name << ": " << q.x << " " << q.y << " " << q.z << " is not an input point";
    }
  }
}

TEST_F(TriangleMeshFile, PartStandsFlushOnABoxAtAHeightFloatCannotRepresent) {
  // A 0.2 m cube (OBJ) on a 0.1 m high plinth (box): touching exactly, so the plinth's top is
  // covered where the cube stands. Area: 24 + 0.16 (plinth) + 0.16 (cube) = 24.32 m^2; a
  // float-rounded z = 0.1 would leave a gap and 0.08 m^2 more.
  Case c = room({0, 0, 0}, {2, 2, 2});
  c.obstructions.push_back(test::box("PLINTH", {0.3, 0.3, 0}, {0.7, 0.7, 0.1}, "wood"));
  c.geometry.push_back(geometry(write("cube.obj", obj(kCubePoints, kCubeTriangles)), 0.2, {0.4, 0.4, 0.1}));
  const BoundarySurface b = build_boundary(c);
  test::expect_relative_near(b.exact_volume, 8 - 0.016 - 0.008, 1e-12, "volume");
  test::expect_relative_near(b.exact_area, 24.32, 1e-12, "area");
  const TetMesh m = tetrahedralise(b, c.mesh);
  EXPECT_NO_THROW(validate_topology(m));
}

TEST_F(TriangleMeshFile, InsideOutFilesAreTurnedOutward) {
  std::vector<glm::dvec3> points;
  std::vector<std::array<std::int32_t, 3>> triangles;
  read_triangle_mesh(geometry(write("inverted.off", off(kTetPoints, reversed(kTetTriangles)))), points, triangles);
  EXPECT_DOUBLE_EQ(test::divergence_volume(points, triangles), 1.0 / 6.0);
}

TEST_F(TriangleMeshFile, ObstructionsFromEveryFormatGiveTheExactFluidVolume) {
  // Room 2 x 2 x 2 minus a cube of edge 0.5 (volume 0.125, OBJ) standing on the floor, minus a
  // tetrahedron of legs 0.8 (volume 0.512 / 6, OFF/PLY/STL) floating in the air.
  for (const std::string ext : {"obj", "off", "ply", "stl"}) {
    Case c = room({0, 0, 0}, {2, 2, 2});
    std::string cube_text = obj(kCubePoints, kCubeTriangles), tet_text;
    if (ext == "obj") tet_text = obj(kTetPoints, kTetTriangles);
    if (ext == "off") tet_text = off(kTetPoints, kTetTriangles);
    if (ext == "ply") tet_text = ply(kTetPoints, kTetTriangles);
    if (ext == "stl") tet_text = stl(kTetPoints, kTetTriangles);
    c.geometry.push_back(geometry(write("cube.obj", cube_text), 0.5, {0.25, 0.25, 0}));
    c.geometry.push_back(geometry(write("tet." + ext, tet_text), 0.8, {1.0, 1.0, 0.75}));
    const double volume = 8 - 0.125 - 0.512 / 6;
    const BoundarySurface b = build_boundary(c);
    test::expect_relative_near(b.exact_volume, volume, 1e-12, ext);
    const TetMesh m = tetrahedralise(b, c.mesh);
    double sum = 0;
    for (std::size_t t = 0; t < m.num_tets(); ++t) sum += m.tet_volume(t);
    test::expect_relative_near(sum, volume, 1e-9, ext);
    EXPECT_NO_THROW(validate_topology(m));
  }
}

TEST_F(TriangleMeshFile, EnclosureFromAFile) {
  // A 2 m cube room read from OBJ, with a box obstruction in a corner.
  Case c = room({0, 0, 0}, {1, 1, 1});
  c.enclosures.clear();
  GeometryFile g = geometry(write("room.obj", obj(kCubePoints, kCubeTriangles)), 2.0);
  g.role = GeometryFile::Role::Enclosure;
  g.material = "wall";
  c.geometry.push_back(g);
  c.obstructions.push_back(test::box("CRATE", {0, 0, 0}, {0.5, 0.5, 0.5}, "wood"));
  const BoundarySurface b = build_boundary(c);
  test::expect_relative_near(b.exact_volume, 8 - 0.125, 1e-12, "volume");
  EXPECT_NEAR(test::material_area(b, c, "wood"), 3 * 0.25, 1e-12);
}

void expect_rejected(const GeometryFile& g, ErrorCategory category, const std::string& why) {
  std::vector<glm::dvec3> points;
  std::vector<std::array<std::int32_t, 3>> triangles;
  const auto [got, message] = test::error_of([&] { read_triangle_mesh(g, points, triangles); });
  EXPECT_EQ(got, category) << message;
  EXPECT_NE(message.find(g.file.string()), std::string::npos) << message;
  EXPECT_NE(message.find(why), std::string::npos) << message;
  EXPECT_NE(message.find("case.toml:30"), std::string::npos) << message;
}

TEST_F(TriangleMeshFile, BrokenFilesAreRejectedNamingTheFile) {
  auto open = kCubeTriangles;
  open.pop_back();
  expect_rejected(geometry(write("open.obj", obj(kCubePoints, open))), ErrorCategory::InputFile, "not closed");
  expect_rejected(geometry(write("open.stl", stl(kCubePoints, open))), ErrorCategory::InputFile, "not closed");
  expect_rejected(geometry(dir_ / "missing.obj"), ErrorCategory::InputFile, "not found");
  expect_rejected(geometry(write("cube.3ds", "3ds")), ErrorCategory::InputFile, "unsupported");
  expect_rejected(geometry(write("garbage.ply", "ply\nthis is not a ply file\n")), ErrorCategory::InputFile,
                  "not a PLY header keyword");  // checked before OpenMesh
  // A list property whose type is garbage (OpenMesh spun and allocated 2 GB on it: fuzzing).
  expect_rejected(geometry(write("bad_list_type.ply",
                                 "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 1\nproperty list uchar i\xff\x89nt vertex_indices\n"
                                 "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
                  ErrorCategory::InputFile, "malformed property");
  // ASCII PLY bodies: a list count of "-3" (OpenMesh read it as 4294967293 and looped for ever:
  // fuzzing), an index outside the vertex list, a word for a number, a file cut short.
  const std::string ply_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n";
  expect_rejected(geometry(write("negative_count.ply", ply_head + "-3 0 1 2\n")), ErrorCategory::InputFile,
                  "face 0 property vertex_indices (list count): '-3' is not a uchar value");
  expect_rejected(geometry(write("index_outside.ply", ply_head + "3 0 1 3\n")), ErrorCategory::InputFile,
                  "vertex index 3 outside 0..2");
  expect_rejected(geometry(write("word.ply", ply_head + "3 0 one 2\n")), ErrorCategory::InputFile,
                  "'one' is not a int value");
  expect_rejected(geometry(write("cut.ply", ply_head + "3 0 1\n")), ErrorCategory::InputFile, "ends inside face 0");
  expect_rejected(geometry(write("huge_count.ply", ply_head + "200 0 1 2\n")), ErrorCategory::InputFile,
                  "is not one the file could hold");
  // OBJ faces: a corner without a vertex index made OpenMesh assert and abort (fuzzing).
  const std::string obj_head = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expect_rejected(geometry(write("corner.obj", obj_head + "f /8 1 2\n")), ErrorCategory::InputFile,
                  "OBJ line 4: face corner '/8' does not start with a vertex index");
  expect_rejected(geometry(write("index.obj", obj_head + "f 1 2 4\n")), ErrorCategory::InputFile,
                  "vertex index 4 names no vertex");
  expect_rejected(geometry(write("zero.obj", obj_head + "f 0 1 2\n")), ErrorCategory::InputFile,
                  "vertex index 0 names no vertex");
  expect_rejected(geometry(write("lowest.obj", obj_head + "f -9223372036854775808 1 2\n")), ErrorCategory::InputFile,
                  "names no vertex");  // the lowest long long: no negation, no overflow
  expect_rejected(geometry(write("two.obj", obj_head + "f 1 2 # a comment\n")), ErrorCategory::InputFile,
                  "at least 3 corners");
  // Relative indices and texture/normal references pass on to the topology checks.
  expect_rejected(geometry(write("relative.obj", obj_head + "f -3/1/1 -2//2 -1\n")), ErrorCategory::InputFile, "closed");
  // Binary bodies: a list count of -3 or 2e9 (OpenMesh looped on both), a cut file.
  auto binary_ply = [](std::int32_t count, bool cut) {
    std::string b =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";
    const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::int32_t face[4] = {count, 0, 1, 2};
    b.append(reinterpret_cast<const char*>(xyz), sizeof xyz);  // the test machines are little-endian
    b.append(reinterpret_cast<const char*>(face), cut ? sizeof face - 4 : sizeof face);
    return b;
  };
  expect_rejected(geometry(write("binary_negative.ply", binary_ply(-3, false))), ErrorCategory::InputFile,
                  "list count -3 is not one");
  expect_rejected(geometry(write("binary_huge.ply", binary_ply(2000000000, false))), ErrorCategory::InputFile,
                  "list count 2e+09 is not one");
  expect_rejected(geometry(write("binary_cut.ply", binary_ply(3, true))), ErrorCategory::InputFile, "ends inside face 0");
  // A well-formed binary body passes to the topology checks (one triangle is not closed).
  expect_rejected(geometry(write("binary_open.ply", binary_ply(3, false))), ErrorCategory::InputFile, "closed");
  // A cube of quads.
  const std::string quads =
      "OFF\n8 6 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
      "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  expect_rejected(geometry(write("quads.off", quads)), ErrorCategory::InputFile, "not a triangle mesh");
  // Two faces of the cube turned the wrong way.
  auto flipped = kCubeTriangles;
  std::swap(flipped[0][1], flipped[0][2]);
  expect_rejected(geometry(write("flipped.obj", obj(kCubePoints, flipped))), ErrorCategory::InputFile, "oriented");
  // Two cubes sharing only a corner vertex: closed, but not a manifold surface.
  std::vector<glm::dvec3> p = kCubePoints;
  auto t = kCubeTriangles;
  for (const auto& v : kCubePoints) p.push_back(v + glm::dvec3(1));
  for (auto f : kCubeTriangles) t.push_back({f[0] + 8, f[1] + 8, f[2] + 8});
  p.erase(p.begin() + 8);  // the second cube's corner (1,1,1) is the first cube's vertex 7
  for (std::size_t i = 12; i < t.size(); ++i)
    for (auto& v : t[i]) v = (v == 8) ? 7 : v - 1;
  expect_rejected(geometry(write("touching.obj", obj(p, t))), ErrorCategory::InputFile, "manifold");
}

TEST_F(TriangleMeshFile, SelfIntersectingMeshIsRejectedNamingTheFile) {
  // Two interpenetrating cubes in one file: each closed, together self-intersecting.
  std::vector<glm::dvec3> p = kCubePoints;
  auto t = kCubeTriangles;
  for (const auto& v : kCubePoints) p.push_back(v + glm::dvec3(0.5, 0.25, 0.125));
  for (auto f : kCubeTriangles) t.push_back({f[0] + 8, f[1] + 8, f[2] + 8});
  Case c = room({-2, -2, -2}, {3, 3, 3});
  c.geometry.push_back(geometry(write("crossing.obj", obj(p, t))));
  const auto [category, message] = test::error_of([&] { build_boundary(c); });
  EXPECT_EQ(category, ErrorCategory::Geometry);
  EXPECT_NE(message.find("crossing.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("intersects itself"), std::string::npos) << message;
}

}  // namespace
}  // namespace vst::mesh
