// solution.h5: per-patch fields, times and reports (every field) read back bit for bit, per-tet fields as
// their float32 rounding (exactly what round_to_stored_precision gives), files of earlier
// builds (float64, unfiltered) still read, a smooth field is stored several times smaller than
// its raw doubles; a solution of another mesh, an inconsistent solution and a damaged file are
// refused with a clear error, and a refused write leaves nothing behind.
#include "solver/stage/solution_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/io/hdf5_util.h"
#include "tests/mesh/io/io_test_util.h"
#include "tests/solver/direct/scenes.h"

namespace vst::solver {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vst_solution_file_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

mesh::MeshFile box_file() {
  mesh::MeshFile f;
  f.mesh = direct::testing::box_mesh(glm::ivec3(2), glm::dvec3(0), glm::dvec3(1));
  for (auto& p : f.mesh.patches) p.material = 0;
  f.material_names = {"wall"};
  return f;
}

SolutionFile random_solution(const mesh::MeshFile& f, int order, std::size_t frames) {
  std::vector<double> times;
  for (std::size_t i = 0; i < frames; ++i) times.push_back(10.0 * double(i));
  SolutionFile s;
  s.solution = Solution(3, f.mesh.patches.size(), f.mesh.num_tets(), order, times, "zone");
  s.band_names = {"R", "G", "B"};
  s.mesh_fingerprint = mesh_fingerprint(f.mesh);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 5.0);
  for (auto& fr : s.solution.frames)
    for (auto* v : {&fr.patch_radiance, &fr.patch_irradiance, &fr.tet_source, &fr.tet_fluence, &fr.tet_flux})
      for (double& x : *v) x = u(rng);
  for (std::size_t i = 0; i < frames; ++i) {
    FrameReport r;
    r.iterations = int(i) + 3;
    r.residual = 1e-7;
    r.converged = true;
    r.energy_rel_error = 2e-12;
    r.source = {1, 2, 3};
    r.absorbed_walls = {0.5, 1, 1.5};
    r.absorbed_gas = {0.5, 1, 1.5};
    r.escaped = {0, 0, 0};
    r.left_out = {"no interreflection: black walls"};
    s.reports.push_back(r);
  }
  s.provenance["case"] = "box.toml";
  return s;
}

// What a float32 dataset gives back for v.
double f32(double v) { return double(static_cast<float>(v)); }

void expect_rounded(const std::vector<double>& written, const std::vector<double>& read, const char* what) {
  ASSERT_EQ(written.size(), read.size()) << what;
  for (std::size_t i = 0; i < written.size(); ++i) {
    ASSERT_EQ(read[i], f32(written[i])) << what << " " << i;
    ASSERT_LE(std::abs(read[i] - written[i]), std::ldexp(std::abs(written[i]), -24)) << what << " " << i;
  }
}

std::string text_of(const fs::path& p) {
  std::ifstream x(p);
  return std::string((std::istreambuf_iterator<char>(x)), std::istreambuf_iterator<char>());
}

TEST(SolutionFile, RoundTripKeepsPatchFieldsExactAndTetFieldsToFloat32) {
  const fs::path d = temp_dir("round_trip");
  const mesh::MeshFile f = box_file();
  const SolutionFile s = random_solution(f, 2, 3);
  write_solution_file(d, s, f);
  ASSERT_TRUE(fs::exists(d / "solution.h5"));
  ASSERT_TRUE(fs::exists(d / "solution.xdmf"));
  const SolutionFile r = read_solution_file(d / "solution.h5");
  EXPECT_EQ(r.band_names, s.band_names);
  EXPECT_EQ(r.mesh_fingerprint, mesh_fingerprint(f.mesh));
  EXPECT_EQ(r.solution.method(), "zone");
  EXPECT_EQ(r.solution.sh_order(), 2);
  ASSERT_EQ(r.solution.frames.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto &a = s.solution.frames[i], &b = r.solution.frames[i];
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.patch_radiance, b.patch_radiance);
    EXPECT_EQ(a.patch_irradiance, b.patch_irradiance);
    expect_rounded(a.tet_source, b.tet_source, "tet_source");
    expect_rounded(a.tet_fluence, b.tet_fluence, "tet_fluence");
    expect_rounded(a.tet_flux, b.tet_flux, "tet_flux");
    EXPECT_NE(a.tet_source, b.tet_source);  // random doubles: rounding shows
    EXPECT_EQ(r.reports[i].iterations, int(i) + 3);
    EXPECT_EQ(r.reports[i].left_out, s.reports[i].left_out);
  }
  EXPECT_EQ(r.provenance.at("case"), "box.toml");
  // The XDMF names every band's fields, says they are float32, and takes the geometry from
  // mesh.h5 beside it.
  const std::string text = text_of(d / "solution.xdmf");
  for (const char* key : {"G_R", "q_B", "E_G", "L_indirect_R", "mesh.h5:/points", "Temporal"})
    EXPECT_NE(text.find(key), std::string::npos) << key;
  // Every item pointing into solution.h5 declares the width its dataset is stored with.
  const std::regex item_re("Precision=\"([48])\" Format=\"HDF\">solution.h5:([^<]+)</DataItem>");
  std::size_t items = 0;
  mesh::h5::Reader h5((d / "solution.h5").string());
  for (std::sregex_iterator it(text.begin(), text.end(), item_re), end; it != end; ++it, ++items) {
    mesh::h5::Dataset ds(H5Dopen2(h5.file.get(), (*it)[2].str().c_str(), H5P_DEFAULT));
    ASSERT_TRUE(ds) << (*it)[2];
    mesh::h5::Datatype type(H5Dget_type(ds.get()));
    EXPECT_EQ(std::to_string(H5Tget_size(type.get())), (*it)[1].str()) << (*it)[2];
  }
  EXPECT_EQ(items, 3u * 3 * 5);  // frames x bands x (G, q, source, E, L_indirect)
}

// Adding a frame to a file rewrites the frames read from it (solve_stage.h): every report field
// must come back as written, or the rewrite would lose it.
TEST(SolutionFile, EveryReportFieldReadsBack) {
  const fs::path d = temp_dir("reports");
  const mesh::MeshFile f = box_file();
  SolutionFile s = random_solution(f, 0, 2);
  for (std::size_t i = 0; i < 2; ++i) {
    FrameReport& r = s.reports[i];
    r.balance_limit = 1e-5;
    r.direct_rel_error = 3e-9 * double(i + 1);
    r.seconds_direct = 1.25;
    r.seconds_solve = 0.5 + double(i);
    r.metrics = {{"gas_zones", 12.0}, {"rays", 4000.0 + double(i)}};  // in name order, as they come back
    r.medium_hash = "00112233445566" + std::to_string(10 + i);
  }
  s.reports[1].converged = false;
  s.reports[1].unconverged = {"band G: residual 1.00e-03 after 2 iterations, tolerance 1.0e-06"};
  write_solution_file(d, s, f);
  const SolutionFile r = read_solution_file(d / "solution.h5");
  ASSERT_EQ(r.reports.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const FrameReport &a = s.reports[i], &b = r.reports[i];
    EXPECT_EQ(b.iterations, a.iterations);
    EXPECT_EQ(b.residual, a.residual);
    EXPECT_EQ(b.converged, a.converged);
    EXPECT_EQ(b.unconverged, a.unconverged);
    EXPECT_EQ(b.energy_rel_error, a.energy_rel_error);
    EXPECT_EQ(b.balance_limit, a.balance_limit);
    EXPECT_EQ(b.direct_rel_error, a.direct_rel_error);
    EXPECT_EQ(b.seconds_direct, a.seconds_direct);
    EXPECT_EQ(b.seconds_solve, a.seconds_solve);
    EXPECT_EQ(b.source, a.source);
    EXPECT_EQ(b.absorbed_walls, a.absorbed_walls);
    EXPECT_EQ(b.absorbed_gas, a.absorbed_gas);
    EXPECT_EQ(b.escaped, a.escaped);
    EXPECT_EQ(b.left_out, a.left_out);
    EXPECT_EQ(b.metrics, a.metrics);
    EXPECT_EQ(b.medium_hash, a.medium_hash);
  }
}

// `vst run` projects the solution it keeps in memory, `vst project` the one it reads: rounded
// first, the two are the same numbers.
TEST(SolutionFile, RoundedSolutionReadsBackBitForBit) {
  const fs::path d = temp_dir("rounded");
  const mesh::MeshFile f = box_file();
  SolutionFile s = random_solution(f, 1, 2);
  round_to_stored_precision(s.solution);
  for (int level : {0, 1, 9}) {
    write_solution_file(d, s, f, level);
    const SolutionFile r = read_solution_file(d / "solution.h5");
    for (std::size_t i = 0; i < 2; ++i) {
      const auto &a = s.solution.frames[i], &b = r.solution.frames[i];
      EXPECT_EQ(a.tet_source, b.tet_source) << level;
      EXPECT_EQ(a.tet_fluence, b.tet_fluence) << level;
      EXPECT_EQ(a.tet_flux, b.tet_flux) << level;
      EXPECT_EQ(a.patch_radiance, b.patch_radiance) << level;
    }
  }
}

// A frame added to a file: the frames it had are copied as stored (here: undeflated, as the
// earlier file was written), the new one encoded; every frame reads back as written, in order.
TEST(SolutionFile, StoredFramesAreCopiedAsTheyAre) {
  const fs::path a = temp_dir("stored_a"), b = temp_dir("stored_b");
  const mesh::MeshFile f = box_file();
  SolutionFile s = random_solution(f, 1, 3);  // t = 0, 10, 20
  round_to_stored_precision(s.solution);
  write_solution_file(a, s, f, 0);
  SolutionFile more = s;
  more.solution.frames.insert(more.solution.frames.begin() + 1, random_solution(f, 1, 2).solution.frames[1]);
  more.solution.frames[1].time = 5;
  round_to_stored_precision(more.solution);
  more.reports.insert(more.reports.begin() + 1, s.reports[0]);
  const StoredFrames stored{a / "solution.h5", {0, -1, 1, 2}};
  write_solution_file(b, more, f, 9, &stored);
  const SolutionFile r = read_solution_file(b / "solution.h5");
  ASSERT_EQ(r.solution.frames.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.solution.frames[i].time, more.solution.frames[i].time);
    EXPECT_EQ(r.solution.frames[i].tet_source, more.solution.frames[i].tet_source) << i;
    EXPECT_EQ(r.solution.frames[i].patch_irradiance, more.solution.frames[i].patch_irradiance) << i;
    EXPECT_EQ(r.reports[i].iterations, more.reports[i].iterations) << i;
  }
  mesh::h5::Reader h5((b / "solution.h5").string());
  auto deflated = [&](const std::string& name) {
    mesh::h5::Dataset ds(H5Dopen2(h5.file.get(), name.c_str(), H5P_DEFAULT));
    mesh::h5::PropertyList dcpl(H5Dget_create_plist(ds.get()));
    for (int i = 0; i < H5Pget_nfilters(dcpl.get()); ++i) {
      unsigned flags = 0, config = 0;
      std::size_t n = 0;
      if (H5Pget_filter2(dcpl.get(), unsigned(i), &flags, &n, nullptr, 0, nullptr, &config) == H5Z_FILTER_DEFLATE)
        return true;
    }
    return false;
  };
  EXPECT_FALSE(deflated("/frame_0000/tet_source"));  // copied from the undeflated file
  EXPECT_TRUE(deflated("/frame_0001/tet_source"));   // written now
  EXPECT_FALSE(deflated("/frame_0003/tet_source"));
  // A stored frame of another time than the one it stands for: refused, nothing written.
  const StoredFrames wrong{a / "solution.h5", {1, -1, 1, 2}};
  EXPECT_THROW(write_solution_file(b, more, f, 9, &wrong), Error);
  EXPECT_EQ(read_solution_file(b / "solution.h5").solution.frames.size(), 4u);
}

// Earlier builds wrote every field as float64 (and other tools may write them unchunked):
// such a file reads, to the last bit.
TEST(SolutionFile, Float64FilesOfEarlierBuildsStillRead) {
  const fs::path d = temp_dir("float64");
  const mesh::MeshFile f = box_file();
  const SolutionFile s = random_solution(f, 1, 2);
  write_solution_file(d, s, f);
  const std::size_t M = f.mesh.num_tets(), nb = 3, K = 4;
  mesh::testing::edit_copy(d / "solution.h5", d / "old.h5", [&](hid_t file) {
    for (std::size_t i = 0; i < 2; ++i) {
      const FrameSolution& fr = s.solution.frames[i];
      const std::string g = i == 0 ? "/frame_0000" : "/frame_0001";
      mesh::testing::replace_dataset(file, g + "/tet_source", H5T_NATIVE_DOUBLE, {M, nb, K}, fr.tet_source.data());
      mesh::testing::replace_dataset(file, g + "/tet_fluence", H5T_NATIVE_DOUBLE, {M, nb}, fr.tet_fluence.data());
      mesh::testing::replace_dataset(file, g + "/tet_flux", H5T_NATIVE_DOUBLE, {M, nb, 3}, fr.tet_flux.data());
    }
  });
  const SolutionFile r = read_solution_file(d / "old.h5");
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r.solution.frames[i].tet_source, s.solution.frames[i].tet_source);
    EXPECT_EQ(r.solution.frames[i].tet_fluence, s.solution.frames[i].tet_fluence);
    EXPECT_EQ(r.solution.frames[i].tet_flux, s.solution.frames[i].tet_flux);
    EXPECT_EQ(r.solution.frames[i].patch_radiance, s.solution.frames[i].patch_radiance);
  }
}

// A smooth light field on a finer box: the file is several times smaller than the doubles it
// holds (f32 halves them; shuffle + deflate take the smooth floats to about a third).
TEST(SolutionFile, SmoothFieldIsStoredSeveralTimesSmallerThanItsDoubles) {
  const fs::path d = temp_dir("smooth");
  mesh::MeshFile f;
  f.mesh = direct::testing::box_mesh(glm::ivec3(16), glm::dvec3(0), glm::dvec3(4));
  for (auto& p : f.mesh.patches) p.material = 0;
  f.material_names = {"wall"};
  SolutionFile s = random_solution(f, 1, 1);
  FrameSolution& fr = s.solution.frames[0];
  const std::size_t M = f.mesh.num_tets();
  for (std::size_t t = 0; t < M; ++t) {
    const glm::dvec3 c = f.mesh.tet_centroid(t);
    const double e = 100.0 * std::exp(-0.3 * glm::dot(c - glm::dvec3(2, 2, 3.5), c - glm::dvec3(2, 2, 3.5)));
    for (std::size_t b = 0; b < 3; ++b) {
      fr.tet_fluence[t * 3 + b] = (1.0 - 0.1 * double(b)) * e;
      for (std::size_t k = 0; k < 4; ++k) fr.tet_source[(t * 3 + b) * 4 + k] = 0.05 * e / double(k + 1);
      for (std::size_t a = 0; a < 3; ++a) fr.tet_flux[(t * 3 + b) * 3 + a] = 0.3 * e * (c[a] - 2.0);
    }
  }
  // Raw: what the tet fields (and their ParaView copies: G, q and the isotropic source per
  // band) take as doubles.
  const double raw = double(M * 3 * (4 + 1 + 3) * 2 * sizeof(double));
  write_solution_file(d, s, f, 0);
  const double plain = double(fs::file_size(d / "solution.h5"));
  write_solution_file(d, s, f);
  const double packed = double(fs::file_size(d / "solution.h5"));
  EXPECT_GT(plain, 0.45 * raw);  // f32 alone: about half
  EXPECT_LT(packed, raw / 4) << packed << " of " << raw << " raw, " << plain << " uncompressed";  // measured: raw / 6.1
}

TEST(SolutionFile, DamagedCompressedChunkNamesTheDataset) {
  const fs::path d = temp_dir("damaged_chunk");
  const mesh::MeshFile f = box_file();
  write_solution_file(d, random_solution(f, 1, 2), f);
  for (const std::string name : {"/frame_0001/tet_source", "/frame_0000/tet_flux", "/frame_0000/patch_radiance"}) {
    SCOPED_TRACE(name);
    const haddr_t addr = mesh::testing::first_chunk_address(d / "solution.h5", name);
    ASSERT_NE(addr, HADDR_UNDEF);
    mesh::testing::flip_byte(d / "solution.h5", d / "flipped.h5", std::size_t(addr) + 5);
    mesh::testing::expect_input_error([&] { read_solution_file(d / "flipped.h5"); }, d / "flipped.h5",
                                      "'" + name + "'");
  }
}

TEST(SolutionFile, FingerprintTellsMeshesApart) {
  mesh::MeshFile a = box_file(), b = box_file();
  EXPECT_EQ(mesh_fingerprint(a.mesh), mesh_fingerprint(b.mesh));
  b.mesh.points[3].x += 1e-12;
  EXPECT_NE(mesh_fingerprint(a.mesh), mesh_fingerprint(b.mesh));
}

TEST(SolutionFile, InconsistentSolutionIsRefusedBeforeWriting) {
  const fs::path d = temp_dir("refused");
  const mesh::MeshFile f = box_file();
  SolutionFile s = random_solution(f, 0, 1);
  s.solution.frames[0].tet_fluence[5] = std::nan("");
  EXPECT_THROW(write_solution_file(d, s, f), Error);
  s = random_solution(f, 0, 1);
  s.solution.frames[0].patch_irradiance.pop_back();
  EXPECT_THROW(write_solution_file(d, s, f), Error);
  EXPECT_TRUE(fs::is_empty(d));  // nothing half-written, no temporary left
}

TEST(SolutionFile, DamagedFilesGiveInputFileErrors) {
  const fs::path d = temp_dir("damaged");
  const mesh::MeshFile f = box_file();
  write_solution_file(d, random_solution(f, 1, 2), f);
  std::ifstream in(d / "solution.h5", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Truncation anywhere: a clear error naming the file, never a crash.
  for (std::size_t cut : {std::size_t(0), std::size_t(100), bytes.size() / 3, bytes.size() / 2, bytes.size() - 10}) {
    const fs::path p = d / ("cut_" + std::to_string(cut) + ".h5");
    std::ofstream(p, std::ios::binary).write(bytes.data(), std::streamsize(cut));
    try {
      read_solution_file(p);
      ADD_FAILURE() << "a file cut at " << cut << " bytes was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.category(), ErrorCategory::InputFile);
      EXPECT_NE(e.where().file.find("cut_"), std::string::npos) << e.what();
    }
  }
  // A mesh file is not a solution file.
  std::ofstream(d / "not.h5") << "plain text";
  EXPECT_THROW(read_solution_file(d / "not.h5"), Error);
}

}  // namespace
}  // namespace vst::solver
