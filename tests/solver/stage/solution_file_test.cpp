// solution.h5: what is written is read back bit for bit; a solution of another mesh, an
// inconsistent solution and a damaged file are refused with a clear error, and a refused
// write leaves nothing behind.
#include "solver/stage/solution_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.h"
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

TEST(SolutionFile, RoundTripIsExact) {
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
    EXPECT_EQ(a.tet_source, b.tet_source);
    EXPECT_EQ(a.tet_fluence, b.tet_fluence);
    EXPECT_EQ(a.tet_flux, b.tet_flux);
    EXPECT_EQ(r.reports[i].iterations, int(i) + 3);
    EXPECT_EQ(r.reports[i].left_out, s.reports[i].left_out);
  }
  EXPECT_EQ(r.provenance.at("case"), "box.toml");
  // The XDMF names every band's fields and takes the geometry from mesh.h5 beside it.
  std::ifstream x(d / "solution.xdmf");
  const std::string text((std::istreambuf_iterator<char>(x)), std::istreambuf_iterator<char>());
  for (const char* key : {"G_R", "q_B", "E_G", "L_indirect_R", "mesh.h5:/points", "Temporal"})
    EXPECT_NE(text.find(key), std::string::npos) << key;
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
