// mesh.h5 + mesh.xdmf: exact round trips, an XDMF whose every data item exists in the .h5 with
// the declared shape, clean vst::Error for damaged files, and atomic writes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include <glm/geometric.hpp>

#include "mesh/io/mesh_file.h"
#include "tests/mesh/io/io_test_util.h"

using namespace vst::mesh;
using namespace vst::mesh::testing;
using glm::dvec3;

namespace {

// The unit cube split into 6 Kuhn tets, with neighbours, boundary faces and one patch per
// cube face filled by hand (the face-matching here is the test's own, not TetMesh's).
TetMesh cube_mesh() {
  TetMesh m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) m.points.push_back(dvec3(i, j, k));
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms) {
    std::array<std::int32_t, 4> t{0, 0, 0, 0};
    int id = 0;
    for (int s = 0; s < 3; ++s) t[std::size_t(s) + 1] = id += 1 << p[s];
    const auto& P = m.points;
    if (glm::dot(P[t[1]] - P[t[0]], glm::cross(P[t[2]] - P[t[0]], P[t[3]] - P[t[0]])) < 0) std::swap(t[2], t[3]);
    m.tets.push_back(t);
  }
  // Face i is opposite vertex i, ordered so that its normal points out of the tet.
  const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<std::int32_t, 3>, std::pair<int, int>> open_faces;
  m.neighbors.assign(m.tets.size(), {0, 0, 0, 0});
  for (int t = 0; t < int(m.tets.size()); ++t)
    for (int i = 0; i < 4; ++i) {
      std::array<std::int32_t, 3> key = {m.tets[t][face[i][0]], m.tets[t][face[i][1]], m.tets[t][face[i][2]]};
      std::sort(key.begin(), key.end());
      if (auto it = open_faces.find(key); it != open_faces.end()) {
        m.neighbors[t][i] = it->second.first;
        m.neighbors[it->second.first][it->second.second] = t;
        open_faces.erase(it);
      } else {
        open_faces[key] = {t, i};
      }
    }
  m.patches.resize(6);
  for (const auto& [key, owner] : open_faces) {
    const auto [t, i] = owner;
    const std::array<std::int32_t, 3> f = {m.tets[t][face[i][0]], m.tets[t][face[i][1]], m.tets[t][face[i][2]]};
    const dvec3 n = glm::normalize(glm::cross(m.points[f[1]] - m.points[f[0]], m.points[f[2]] - m.points[f[0]]));
    int patch = 0;
    for (int a = 0; a < 3; ++a)
      if (std::abs(n[a]) > 0.5) patch = 2 * a + (n[a] > 0);
    m.neighbors[t][i] = -1 - int(m.boundary_faces.size());
    m.boundary_faces.push_back(f);
    m.boundary_face_tet.push_back(t);
    m.boundary_face_patch.push_back(patch);
    Patch& q = m.patches[std::size_t(patch)];
    q.material = patch % 2;
    q.region = patch == 5 ? 0 : -1;
    q.surface = patch;
    q.area = 1.0;
    q.normal = n;
    q.centroid = dvec3(0.5) + 0.5 * n;
  }
  return m;
}

MeshFile sample_file() {
  MeshFile f;
  f.mesh = cube_mesh();
  f.material_names = {"concrete wall", "EXIT sign — grün ✓"};
  f.medium_quantity = vst::MediumSettings::Quantity::Extinction;
  f.medium_times = {0.0, 12.5, 1.0 / 3.0 + 30};
  for (std::size_t k = 0; k < f.medium_times.size(); ++k) {
    std::vector<double> frame;
    for (std::size_t t = 0; t < f.mesh.tets.size(); ++t) frame.push_back(0.1 * double(k) + std::sqrt(double(t)) * 1e-3);
    f.medium_frames.push_back(frame);
  }
  f.stats.num_points = 8;
  f.stats.num_tets = 6;
  f.stats.num_boundary_faces = 12;
  f.stats.num_patches = 6;
  double v = 0.1;
  for (double* field :
       {&f.stats.fluid_volume_exact, &f.stats.tet_volume_sum, &f.stats.volume_rel_error, &f.stats.boundary_area_exact,
        &f.stats.boundary_area_sum, &f.stats.area_rel_error, &f.stats.min_dihedral_deg, &f.stats.max_dihedral_deg,
        &f.stats.max_radius_edge_ratio, &f.stats.min_tet_volume, &f.stats.max_tet_volume, &f.stats.seconds_geometry,
        &f.stats.seconds_tetgen, &f.stats.seconds_medium, &f.stats.seconds_total})
    *field = (v *= 1.7) / 3;  // distinct, non-representable-in-decimal values
  f.provenance["case_sha256"] = "9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08";
  f.provenance["left_out"] = "albedo 0 -> no scattering iterations; no sharp light sources -> no direct split";
  f.provenance["empty value"] = "";
  f.provenance["settings"] = std::string(200000, 'x') + " end";  // beyond the 64 KiB compact attribute limit
  return f;
}

void expect_equal(const MeshFile& a, const MeshFile& b) {
  EXPECT_EQ(a.mesh.points, b.mesh.points);
  EXPECT_EQ(a.mesh.tets, b.mesh.tets);
  EXPECT_EQ(a.mesh.neighbors, b.mesh.neighbors);
  EXPECT_EQ(a.mesh.boundary_faces, b.mesh.boundary_faces);
  EXPECT_EQ(a.mesh.boundary_face_tet, b.mesh.boundary_face_tet);
  EXPECT_EQ(a.mesh.boundary_face_patch, b.mesh.boundary_face_patch);
  ASSERT_EQ(a.mesh.patches.size(), b.mesh.patches.size());
  for (std::size_t p = 0; p < a.mesh.patches.size(); ++p) {
    const Patch &x = a.mesh.patches[p], &y = b.mesh.patches[p];
    EXPECT_EQ(x.material, y.material);
    EXPECT_EQ(x.region, y.region);
    EXPECT_EQ(x.surface, y.surface);
    EXPECT_EQ(x.area, y.area);
    EXPECT_EQ(x.normal, y.normal);
    EXPECT_EQ(x.centroid, y.centroid);
  }
  EXPECT_EQ(a.material_names, b.material_names);
  EXPECT_EQ(a.medium_quantity, b.medium_quantity);
  EXPECT_EQ(a.medium_times, b.medium_times);
  EXPECT_EQ(a.medium_frames, b.medium_frames);
  EXPECT_EQ(a.provenance, b.provenance);
  const MeshStatistics &s = a.stats, &t = b.stats;
  EXPECT_EQ(s.num_points, t.num_points);
  EXPECT_EQ(s.num_tets, t.num_tets);
  EXPECT_EQ(s.num_boundary_faces, t.num_boundary_faces);
  EXPECT_EQ(s.num_patches, t.num_patches);
  EXPECT_EQ(s.fluid_volume_exact, t.fluid_volume_exact);
  EXPECT_EQ(s.tet_volume_sum, t.tet_volume_sum);
  EXPECT_EQ(s.volume_rel_error, t.volume_rel_error);
  EXPECT_EQ(s.boundary_area_exact, t.boundary_area_exact);
  EXPECT_EQ(s.boundary_area_sum, t.boundary_area_sum);
  EXPECT_EQ(s.area_rel_error, t.area_rel_error);
  EXPECT_EQ(s.min_dihedral_deg, t.min_dihedral_deg);
  EXPECT_EQ(s.max_dihedral_deg, t.max_dihedral_deg);
  EXPECT_EQ(s.max_radius_edge_ratio, t.max_radius_edge_ratio);
  EXPECT_EQ(s.min_tet_volume, t.min_tet_volume);
  EXPECT_EQ(s.max_tet_volume, t.max_tet_volume);
  EXPECT_EQ(s.seconds_geometry, t.seconds_geometry);
  EXPECT_EQ(s.seconds_tetgen, t.seconds_tetgen);
  EXPECT_EQ(s.seconds_medium, t.seconds_medium);
  EXPECT_EQ(s.seconds_total, t.seconds_total);
}

std::vector<hsize_t> dataset_dims(const fs::path& h5, const std::string& name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::vector<hsize_t> dims;
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return dims;
  const hid_t ds = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  if (ds >= 0) {
    const hid_t space = H5Dget_space(ds);
    dims.resize(std::size_t(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    H5Sclose(space);
    H5Dclose(ds);
  }
  H5Fclose(f);
  return dims;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(MeshFile, RoundTripReproducesEveryArrayExactly) {
  ScratchFolder dir;
  const MeshFile original = sample_file();
  write_mesh_file(dir.path(), original);
  EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"mesh.h5", "mesh.xdmf"}));  // no temporaries left
  expect_equal(read_mesh_file(dir / "mesh.h5"), original);
}

TEST(MeshFile, RoundTripOfAnEmptyMeshWithoutMedium) {
  ScratchFolder dir;
  MeshFile empty;
  write_mesh_file(dir.path(), empty);
  expect_equal(read_mesh_file(dir / "mesh.h5"), empty);
  const std::string xdmf = read_bytes(dir / "mesh.xdmf");
  EXPECT_EQ(count(xdmf, "CollectionType=\"Temporal\""), 0u);  // no frames: one spatial collection
  EXPECT_EQ(count(xdmf, "CollectionType=\"Spatial\""), 1u);
  EXPECT_EQ(count(xdmf, "TopologyType=\"Tetrahedron\""), 1u);
  EXPECT_EQ(count(xdmf, "TopologyType=\"Triangle\""), 1u);
  EXPECT_EQ(count(xdmf, "<DataItem"), 6u);
}

TEST(MeshFile, XdmfDescribesTheDatasetsOfTheH5File) {
  ScratchFolder dir;
  const MeshFile m = sample_file();
  write_mesh_file(dir.path(), m);
  const std::string xdmf = read_bytes(dir / "mesh.xdmf");
  EXPECT_NE(xdmf.find("<Xdmf Version=\"3.0\">"), std::string::npos);
  // A temporal collection of frames; each frame a spatial collection of the tets (with that
  // frame's medium) and the boundary (patch, material): the layout ParaView's Xdmf3 readers
  // show as two blocks at every time step.
  const std::size_t T = m.medium_times.size();
  EXPECT_EQ(count(xdmf, "GridType=\"Collection\" CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(count(xdmf, "GridType=\"Collection\" CollectionType=\"Spatial\""), T);
  EXPECT_EQ(count(xdmf, "<Grid "), count(xdmf, "</Grid>"));
  EXPECT_EQ(count(xdmf, "<Grid Name=\"tets\" GridType=\"Uniform\">"), T);
  EXPECT_EQ(count(xdmf, "<Grid Name=\"boundary\" GridType=\"Uniform\">"), T);
  EXPECT_EQ(count(xdmf, "TopologyType=\"Tetrahedron\""), T);
  EXPECT_EQ(count(xdmf, "TopologyType=\"Triangle\""), T);
  EXPECT_EQ(count(xdmf, "<Attribute Name=\"patch\""), T);
  EXPECT_EQ(count(xdmf, "<Attribute Name=\"material\""), T);
  EXPECT_EQ(count(xdmf, "<Attribute Name=\"extinction_coefficient\""), T);
  for (std::size_t f = 0; f < T; ++f) EXPECT_EQ(count(xdmf, "mesh.h5:/medium/frame_000" + std::to_string(f) + "<"), 1u);
  // Frame times are written so that they parse back to the same doubles.
  const std::regex time_re("<Time Value=\"([^\"]+)\"/>");
  std::vector<double> times;
  for (std::sregex_iterator it(xdmf.begin(), xdmf.end(), time_re), end; it != end; ++it)
    times.push_back(std::stod((*it)[1]));
  EXPECT_EQ(times, m.medium_times);
  // Every heavy data item names a dataset of mesh.h5 (by relative path) with the declared shape.
  const std::regex item_re("<DataItem Dimensions=\"([^\"]+)\"[^>]*Format=\"HDF\">([^:<]+):([^<]+)</DataItem>");
  std::size_t items = 0;
  for (std::sregex_iterator it(xdmf.begin(), xdmf.end(), item_re), end; it != end; ++it, ++items) {
    EXPECT_EQ((*it)[2].str(), "mesh.h5");
    std::vector<hsize_t> declared;
    std::istringstream dims((*it)[1].str());
    for (hsize_t d; dims >> d;) declared.push_back(d);
    EXPECT_EQ(dataset_dims(dir / "mesh.h5", (*it)[3].str()), declared) << (*it)[3].str();
  }
  EXPECT_EQ(items, 7 * T);  // per frame: tets, points, medium; faces, points, patch, material
  EXPECT_EQ(count(xdmf, "<DataItem"), items);
}

TEST(MeshFile, BoundaryMaterialFollowsThePatches) {
  ScratchFolder dir;
  const MeshFile m = sample_file();
  write_mesh_file(dir.path(), m);
  const hid_t f = H5Fopen((dir / "mesh.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t ds = H5Dopen2(f, "/boundary/material", H5P_DEFAULT);
  std::vector<int> material(m.mesh.boundary_faces.size());
  ASSERT_GE(H5Dread(ds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, material.data()), 0);
  H5Dclose(ds);
  H5Fclose(f);
  for (std::size_t b = 0; b < material.size(); ++b)
    EXPECT_EQ(material[b], m.mesh.patches[std::size_t(m.mesh.boundary_face_patch[b])].material);
}

TEST(MeshFile, ReadsFixedLengthMaterialNames) {
  // Other writers (h5py with np.bytes_, C tools) store fixed-length, NUL-padded strings.
  ScratchFolder dir;
  const MeshFile m = sample_file();
  write_mesh_file(dir.path(), m);
  edit_copy(dir / "mesh.h5", dir / "fixed.h5", [&](hid_t f) {
    const std::size_t width = 40;
    std::vector<char> raw(width * m.material_names.size(), '\0');
    for (std::size_t i = 0; i < m.material_names.size(); ++i) m.material_names[i].copy(raw.data() + i * width, width);
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, width);
    H5Tset_strpad(t, H5T_STR_NULLPAD);
    H5Tset_cset(t, H5T_CSET_UTF8);
    replace_dataset(f, "/materials/names", t, {m.material_names.size()}, raw.data());
    H5Tclose(t);
  });
  EXPECT_EQ(read_mesh_file(dir / "fixed.h5").material_names, m.material_names);
}

TEST(MeshFile, MissingUnreadableAndForeignFilesAreInputErrors) {
  ScratchFolder dir;
  auto read = [](const fs::path& p) { return [p] { read_mesh_file(p); }; };
  expect_input_error(read(dir / "nope.h5"), dir / "nope.h5", "does not exist");
  expect_input_error(read(dir.path()), dir.path(), "folder");
  write_bytes(dir / "empty.h5", "");
  expect_input_error(read(dir / "empty.h5"), dir / "empty.h5", "not an HDF5 file");
  write_bytes(dir / "noise.h5", random_bytes(5000, 7));
  expect_input_error(read(dir / "noise.h5"), dir / "noise.h5", "not an HDF5 file");
  // An HDF5 file that is not a mesh file.
  const hid_t f = H5Fcreate((dir / "other.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  expect_input_error(read(dir / "other.h5"), dir / "other.h5", "not a VST mesh file");
}

TEST(MeshFile, TruncatedFilesAreInputErrors) {
  ScratchFolder dir;
  write_mesh_file(dir.path(), sample_file());
  const std::string bytes = read_bytes(dir / "mesh.h5");
  ASSERT_GT(bytes.size(), 2000u);
  for (std::size_t cut : truncation_offsets(bytes.size())) {
    const fs::path p = dir / ("cut_" + std::to_string(cut) + ".h5");
    write_bytes(p, bytes.substr(0, cut));
    SCOPED_TRACE("cut at byte " + std::to_string(cut));
    expect_input_error([&] { read_mesh_file(p); }, p, "");
  }
}

TEST(MeshFile, DamagedContentsNameTheDataset) {
  ScratchFolder dir;
  const MeshFile m = sample_file();
  write_mesh_file(dir.path(), m);
  const fs::path good = dir / "mesh.h5", bad = dir / "bad.h5";
  auto check = [&](const std::function<void(hid_t)>& edit, const std::string& needle) {
    SCOPED_TRACE(needle);
    edit_copy(good, bad, edit);
    expect_input_error([&] { read_mesh_file(bad); }, bad, needle);
  };
  const std::int32_t three_columns[6][3] = {};
  const double points_as_ints[8][3] = {};
  std::vector<std::int32_t> tets(4 * m.mesh.tets.size(), 0);
  tets[5] = 8;  // there are 8 points
  std::vector<double> frame = m.medium_frames[1];
  frame[2] = NAN;
  std::vector<std::int32_t> neighbors(4 * m.mesh.tets.size(), 0);
  neighbors[3] = -13;                                                  // boundary face 12 of 12
  std::vector<std::int32_t> patches(m.mesh.boundary_faces.size(), 6);  // patch 6 of 6
  check([](hid_t f) { H5Ldelete(f, "/neighbors", H5P_DEFAULT); }, "missing dataset '/neighbors'");
  check([](hid_t f) { H5Ldelete(f, "/medium/frame_0002", H5P_DEFAULT); }, "'/medium/frame_0002'");
  check([](hid_t f) { H5Ldelete(f, "/boundary", H5P_DEFAULT); }, "'/boundary/faces'");
  check([&](hid_t f) { replace_dataset(f, "/tets", H5T_NATIVE_INT32, {6, 3}, three_columns); }, "'/tets' has shape (6, 3)");
  check(
      [&](hid_t f) {
        replace_dataset(f, "/points", H5T_NATIVE_INT32, {8, 3}, points_as_ints);
      },
      "'/points' must hold floating-point");
  check([&](hid_t f) { replace_dataset(f, "/tets", H5T_NATIVE_INT32, {6, 4}, tets.data()); }, "'/tets' row 1");
  check(
      [&](hid_t f) {
        replace_dataset(f, "/neighbors", H5T_NATIVE_INT32, {6, 4}, neighbors.data());
      },
      "'/neighbors' row 0");
  check([&](hid_t f) { replace_dataset(f, "/boundary/patch", H5T_NATIVE_INT32, {12}, patches.data()); },
        "'/boundary/patch'");
  check([&](hid_t f) { replace_dataset(f, "/medium/frame_0001", H5T_NATIVE_DOUBLE, {6}, frame.data()); },
        "'/medium/frame_0001' tet 2");
  check([&](hid_t f) { replace_dataset(f, "/medium/frame_0001", H5T_NATIVE_DOUBLE, {5}, frame.data()); },
        "'/medium/frame_0001' has shape (5)");
  check([](hid_t f) { H5Adelete_by_name(f, "/statistics", "min_dihedral_deg", H5P_DEFAULT); },
        "'min_dihedral_deg' of '/statistics'");
  check(
      [](hid_t f) {
        const std::int64_t v = 99;
        H5Adelete(f, "format_version");
        const hid_t s = H5Screate(H5S_SCALAR),
                    a = H5Acreate2(f, "format_version", H5T_STD_I64LE, s, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, H5T_NATIVE_INT64, &v);
        H5Aclose(a);
        H5Sclose(s);
      },
      "format version 99");
}

TEST(MeshFile, DamagedNumbersFailTheirChecksum) {
  // A flipped bit in raw data would otherwise read as a wrong coordinate or a wrong index
  // still in range; every dataset carries a Fletcher-32 checksum per chunk.
  ScratchFolder dir;
  write_mesh_file(dir.path(), sample_file());
  for (const std::string name : {"/points", "/tets", "/boundary/patch", "/medium/frame_0001", "/materials/names"}) {
    SCOPED_TRACE(name);
    const haddr_t addr = first_chunk_address(dir / "mesh.h5", name);
    ASSERT_NE(addr, HADDR_UNDEF);
    flip_byte(dir / "mesh.h5", dir / "flipped.h5", std::size_t(addr) + 2);
    expect_input_error([&] { read_mesh_file(dir / "flipped.h5"); }, dir / "flipped.h5", "'" + name + "'");
  }
}

TEST(MeshFile, FailedWriteLeavesNoFileBehind) {
  ScratchFolder dir;
  // mesh.h5 cannot be renamed into place over a folder: the write fails at its very end.
  fs::create_directories(dir / "mesh.h5");
  EXPECT_THROW(write_mesh_file(dir.path(), sample_file()), vst::Error);
  EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"mesh.h5"}));  // no .xdmf, no temporaries
  EXPECT_TRUE(fs::is_directory(dir / "mesh.h5"));
}

TEST(MeshFile, InconsistentDataIsRefusedAndTheOldFileKept) {
  ScratchFolder dir;
  const MeshFile good = sample_file();
  write_mesh_file(dir.path(), good);
  MeshFile bad = good;
  bad.medium_frames[1].pop_back();  // one value short
  try {
    write_mesh_file(dir.path(), bad);
    ADD_FAILURE() << "no error";
  } catch (const vst::Error& e) {
    EXPECT_EQ(e.category(), vst::ErrorCategory::Internal);
    EXPECT_NE(std::string(e.what()).find("/medium/frame_0001"), std::string::npos) << e.what();
  }
  bad = good;
  bad.mesh.patches[0].material = 2;  // only two material names
  EXPECT_THROW(write_mesh_file(dir.path(), bad), vst::Error);
  EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"mesh.h5", "mesh.xdmf"}));
  expect_equal(read_mesh_file(dir / "mesh.h5"), good);
}

TEST(MeshFile, WritesIntoANewFolderAndReplacesAnOldFile) {
  ScratchFolder dir;
  MeshFile first = sample_file();
  write_mesh_file(dir / "out" / "nested", first);
  MeshFile second = first;
  second.medium_times = {5.0};
  second.medium_frames = {first.medium_frames[0]};
  second.medium_quantity = vst::MediumSettings::Quantity::SootDensity;
  write_mesh_file(dir / "out" / "nested", second);
  expect_equal(read_mesh_file(dir / "out" / "nested" / "mesh.h5"), second);
  const std::string xdmf = read_bytes(dir / "out" / "nested" / "mesh.xdmf");
  EXPECT_EQ(count(xdmf, "<Time "), 1u);
  EXPECT_EQ(count(xdmf, "<Attribute Name=\"soot_density\""), 1u);
}
