// The vst command line as a user meets it: bad input gives "vst: error: ..." naming the file,
// the exit code of its class (core/error.h: 1 input, 3 numerical, 4 unconverged, 5 output) and
// no output file; good input gives mesh.h5 + mesh.xdmf.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

#include "mesh/io/mesh_file.h"
#include "solver/stage/solution_file.h"
#include "tests/app/cli_run.h"

namespace fs = std::filesystem;

namespace {
using vst::testing::CliRun;
using vst::testing::run_vst;
fs::path temp_dir(const std::string& name) { return vst::testing::temp_dir("vst_cli", name); }

void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

const std::string kBox = R"(schema = 1
[mesh]
patch_size = 0.5
max_tet_volume = 0.05
[[enclosure]]
min = [0, 0, 0]
max = [2, 1, 1]
[[obstruction]]
min = [0.8, 0, 0]
max = [1.2, 0.5, 0.5]
[medium]
type = "homogeneous"
value = 1e-5
)";
// A point light and a small camera "view" for kBox.
const std::string kLitView = R"([[light]]
type = "point"
position = [1.5, 0.5, 0.9]
intensity = 100
[[camera]]
name = "view"
position = [0.2, 0.5, 0.5]
look_at = [2, 0.5, 0.5]
resolution = [16, 12]
samples_per_pixel = 1
)";
}  // namespace

TEST(Cli, HelpListsEverySubcommand) {
  const CliRun r = run_vst("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"check", "mesh", "solve", "project", "run", "validate", "--output-dir", "--threads", "--log-level",
                        "--define", "Exit codes:", "4  the solve did not converge"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
  const CliRun solve = run_vst("solve --help");
  EXPECT_EQ(solve.status, 0);
  EXPECT_NE(solve.output.find("--allow-unconverged"), std::string::npos) << solve.output;
}

TEST(Cli, MissingInputSaysSoAndFails) {
  const fs::path d = temp_dir("missing");
  write(d / "case.toml", kBox);
  // The solver reads the mesh stage's file: without mesh.h5 it says so.
  const CliRun r = run_vst("solve " + (d / "case.toml").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("vst: error:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run 'vst mesh' first"), std::string::npos) << r.output;
  // The projection reads the mesh stage's file, never its code: without mesh.h5 it says so.
  const CliRun p = run_vst("project " + (d / "case.toml").string());
  EXPECT_EQ(p.status, 1);
  EXPECT_NE(p.output.find("run 'vst mesh' first"), std::string::npos) << p.output;
  const CliRun v = run_vst("validate no_such_comparison");
  EXPECT_EQ(v.status, 1);
  EXPECT_NE(v.output.find("no comparison of that name"), std::string::npos) << v.output;
}

TEST(Cli, BadCaseFailsWithLocationAndWritesNothing) {
  const fs::path d = temp_dir("bad");
  struct Bad {
    std::string text, needle;
  };
  const std::vector<Bad> bad = {
      {"schema = 1\n[[enclosure]\n", "case.toml:2"},
      {kBox + "[output]\ndirr = \"x\"\n", "unknown key 'dirr'"},
      {kBox + "[mesh]\n", "error"},  // [mesh] defined twice: TOML error
      {"schema = 1\n[[enclosure]]\nmin = [0, 0, 0]\nmax = [-1, 1, 1]\n", "extent"},
      {"schema = 1\n[[enclosure]]\nmin = [0, 0, 0]\nmax = [1, 1, 1]\n[medium]\ntype = \"homogeneous\"\nvalue = nan\n",
       "finite"},
      {"schema = 1\n[[enclosure]]\nmin = [0, 0, 0]\nmax = [1, 1, 1]\n[medium]\ntype = \"homogeneous\"\nvalue = -1\n",
       "medium.value"},
      {"schema = 1\n[[enclosure]]\nmin = [0, 0, 0]\nmax = [1, 1, 1]\n[[geometry]]\nfile = \"none.obj\"\n", "not found"},
  };
  for (const auto& b : bad) {
    write(d / "case.toml", b.text);
    for (const char* sub : {"check", "mesh"}) {
      const CliRun r = run_vst(std::string(sub) + " -o " + (d / "out").string() + " " + (d / "case.toml").string());
      EXPECT_EQ(r.status, 1) << b.text;
      EXPECT_EQ(r.output.rfind("vst: error: ", 0), 0u) << r.output;
      EXPECT_NE(r.output.find("case.toml"), std::string::npos) << r.output;
      EXPECT_NE(r.output.find(b.needle), std::string::npos) << r.output;
      EXPECT_FALSE(fs::exists(d / "out" / "mesh.h5"));
    }
  }
}

TEST(Cli, OpenMeshFileIsRejected) {
  const fs::path d = temp_dir("open");
  // A cube with its top face missing: not closed.
  write(d / "open.obj",
        "v 0.2 0.2 0.2\nv 0.4 0.2 0.2\nv 0.4 0.4 0.2\nv 0.2 0.4 0.2\nv 0.2 0.2 0.4\nv 0.4 0.2 0.4\nv 0.4 0.4 0.4\n"
        "v 0.2 0.4 0.4\nf 1 3 2\nf 1 4 3\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  write(d / "case.toml", "schema = 1\n[[enclosure]]\nmin = [0, 0, 0]\nmax = [1, 1, 1]\n[[geometry]]\nfile = \"open.obj\"\n");
  const CliRun r = run_vst("mesh -o " + (d / "out").string() + " " + (d / "case.toml").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("open.obj"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out" / "mesh.h5"));
}

TEST(Cli, MeshWritesFilesAndRefusesToOverwriteWithoutFlag) {
  const fs::path d = temp_dir("mesh");
  write(d / "case.toml", kBox);
  const CliRun r = run_vst("mesh -q " + (d / "case.toml").string());
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(d / "out" / "mesh.h5"));
  ASSERT_TRUE(fs::exists(d / "out" / "mesh.xdmf"));
  const auto m = vst::mesh::read_mesh_file(d / "out" / "mesh.h5");
  EXPECT_NEAR(m.stats.tet_volume_sum, 2.0 - 0.4 * 0.5 * 0.5, 1e-9 * 2.0);
  ASSERT_EQ(m.medium_frames.size(), 1u);
  EXPECT_EQ(m.medium_frames[0].size(), m.mesh.num_tets());
  const auto before = fs::last_write_time(d / "out" / "mesh.h5");
  const CliRun again = run_vst("mesh -q " + (d / "case.toml").string());
  EXPECT_EQ(again.status, 5);  // an output error: the result would be overwritten
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(d / "out" / "mesh.h5"), before);
  const CliRun forced = run_vst("mesh -q --overwrite " + (d / "case.toml").string());
  EXPECT_EQ(forced.status, 0) << forced.output;
  // No temporary files left in the output folder.
  for (const auto& e : fs::directory_iterator(d / "out"))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(Cli, OverrideChangesTheMesh) {
  const fs::path d = temp_dir("override");
  write(d / "case.toml", kBox);
  ASSERT_EQ(run_vst("mesh -q -o " + (d / "a").string() + " " + (d / "case.toml").string()).status, 0);
  ASSERT_EQ(run_vst("mesh -q -o " + (d / "b").string() + " -D mesh.max_tet_volume=0.002 -D mesh.patch_size=0.5 " +
                    (d / "case.toml").string())
                .status,
            0);
  const auto a = vst::mesh::read_mesh_file(d / "a" / "mesh.h5");
  const auto b = vst::mesh::read_mesh_file(d / "b" / "mesh.h5");
  EXPECT_GT(b.mesh.num_tets(), a.mesh.num_tets());
  EXPECT_LE(b.stats.max_tet_volume, 0.002 * (1 + 1e-9));
  const CliRun bad =
      run_vst("mesh -q -D mesh.max_tet_volume=-1 -o " + (d / "c").string() + " " + (d / "case.toml").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("mesh.max_tet_volume"), std::string::npos) << bad.output;
}

TEST(Cli, RunWritesImagesSensorsAndMetrics) {
  const fs::path d = temp_dir("run");
  write(d / "case.toml", kBox + kLitView + R"([[sensor]]
name = "floor"
min = [0.1, 0.1, 0.05]
max = [1.9, 0.9, 0.05]
resolution = [6, 3]
)");
  const CliRun r = run_vst("run -q " + (d / "case.toml").string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"mesh.h5", "solution.h5", "solution.xdmf", "metrics.json", "images/view_f0000.exr",
                        "images/view_f0000.png", "images/view_f0000_false.png", "sensors/floor_f0000.csv"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;
  // The default solver (zone) ran and says what it did and what the scene did not need.
  EXPECT_NE(r.output.find("solve zone frame"), std::string::npos) << r.output;
  const std::string m = slurp(d / "out" / "metrics.json");
  EXPECT_NE(m.find("\"solution\": \"zone\""), std::string::npos) << m.substr(0, 400);
  // A second run refuses before it starts, so neither mesh.h5 nor the images change.
  const auto before = fs::last_write_time(d / "out" / "mesh.h5");
  const CliRun again = run_vst("run -q " + (d / "case.toml").string());
  EXPECT_EQ(again.status, 5);
  EXPECT_EQ(fs::last_write_time(d / "out" / "mesh.h5"), before);
}

TEST(Cli, ExitCodesSeparateTheClassesOfFailure) {
  const fs::path d = temp_dir("exit");
  write(d / "case.toml", kBox);
  const std::string c = (d / "case.toml").string();
  // Input: an unknown key, a bad enum value, a command-line mistake.
  write(d / "bad.toml", kBox + "[solver]\nmetod = \"dom\"\n");
  EXPECT_EQ(run_vst("check " + (d / "bad.toml").string()).status, 1);
  write(d / "bad.toml", kBox + "[solver]\nscheme = \"upwind\"\n");
  const CliRun scheme = run_vst("check " + (d / "bad.toml").string());
  EXPECT_EQ(scheme.status, 1);
  EXPECT_NE(scheme.output.find("bad.toml:15"), std::string::npos) << scheme.output;
  EXPECT_EQ(run_vst("check --no-such-option " + c).status, 1);
  EXPECT_EQ(run_vst("check -D solver.method=fast " + c).status, 1);
  // Output: the mesh stage refuses to replace its own result.
  ASSERT_EQ(run_vst("mesh -q -o " + (d / "out").string() + " " + c).status, 0);
  EXPECT_EQ(run_vst("mesh -q -o " + (d / "out").string() + " " + c).status, 5);
  // Numerical: walls so bright (5e307 cd/m^2, reflectance 0.99) that the radiosities overflow.
  write(d / "hot.toml", kBox + "[[material]]\nname = \"default\"\nreflectance = 0.99\nluminance = 5e307\n");
  const CliRun hot = run_vst("run -q -o " + (d / "hot").string() + " " + (d / "hot.toml").string());
  EXPECT_EQ(hot.status, 3) << hot.output;
  EXPECT_NE(hot.output.find("vst: error: numerical error: zone"), std::string::npos) << hot.output;
  // Success, also through -D overrides of the typed settings.
  EXPECT_EQ(run_vst("check -D solver.method=none -D solver.bands=grey " + c).status, 0);
}

// A DOM solve with too few sweeps for its tolerance: the solution is written and marked, the
// command warns per frame and band and exits 4; `vst run` stops before the projection.
TEST(Cli, UnconvergedSolveWarnsAndExits4UnlessAllowed) {
  const fs::path d = temp_dir("unconverged");
  write(d / "case.toml", kBox + "albedo = 0.95\n" + kLitView + R"([solver]
method = "dom"
quadrature = "S2"
tolerance = 1e-12
max_iterations = 2
)");
  const std::string c = (d / "case.toml").string();
  ASSERT_EQ(run_vst("mesh -q " + c).status, 0);
  const CliRun r = run_vst("solve -q " + c);
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("[warning] solve dom frame 0 (t = 0 s) did not converge: band R: residual"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--allow-unconverged"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(d / "out" / "solution.h5"));  // written, to inspect
  const auto s = vst::solver::read_solution_file(d / "out" / "solution.h5");
  ASSERT_EQ(s.reports.size(), 1u);
  EXPECT_FALSE(s.reports[0].converged);
  EXPECT_FALSE(s.reports[0].unconverged.empty());
  EXPECT_DOUBLE_EQ(s.reports[0].balance_limit, 1e-11);
  // Accepted explicitly: exit 0, still marked in the file.
  const CliRun allowed = run_vst("solve -q --overwrite --allow-unconverged " + c);
  EXPECT_EQ(allowed.status, 0) << allowed.output;
  EXPECT_NE(allowed.output.find("accepting an unconverged solution"), std::string::npos) << allowed.output;
  EXPECT_FALSE(vst::solver::read_solution_file(d / "out" / "solution.h5").reports[0].converged);
  // The projection of a marked solution says so.
  const CliRun project = run_vst("project -q " + c);
  EXPECT_EQ(project.status, 0) << project.output;
  EXPECT_NE(project.output.find("marked unconverged"), std::string::npos) << project.output;
  // vst run: stops after the solve, before any image.
  const CliRun run = run_vst("run -q -o " + (d / "run").string() + " " + c);
  EXPECT_EQ(run.status, 4) << run.output;
  EXPECT_TRUE(fs::exists(d / "run" / "solution.h5"));
  EXPECT_FALSE(fs::exists(d / "run" / "metrics.json"));
  const CliRun run_allowed = run_vst("run -q --allow-unconverged -o " + (d / "run2").string() + " " + c);
  EXPECT_EQ(run_allowed.status, 0) << run_allowed.output;
  EXPECT_TRUE(fs::exists(d / "run2" / "metrics.json"));
  // Enough sweeps: converged, exit 0, nothing to warn about.
  const CliRun ok = run_vst("solve -q --overwrite -D solver.tolerance=1e-6 -D solver.max_iterations=500 " + c);
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_EQ(ok.output.find("did not converge"), std::string::npos) << ok.output;
  EXPECT_TRUE(vst::solver::read_solution_file(d / "out" / "solution.h5").reports[0].converged);
}

// ---- many views without editing the case (issue 16) ------------------------------------------
namespace {
const std::string kViews = kBox + kLitView + R"([[camera_path]]
name = "walk"
points = [[0.3, 0.7, 0.6], [1.7, 0.7, 0.6]]
spacing = 1.0
resolution = [8, 6]
samples_per_pixel = 1
[solver]
method = "none"
)";

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}
}  // namespace

TEST(Cli, ViewsAndCameraPathsMergeIntoMetricsAndBadOptionsChangeNothing) {
  const fs::path d = temp_dir("views");
  write(d / "case.toml", kViews);
  const std::string c = (d / "case.toml").string(), metrics = (d / "out" / "metrics.json").string();
  const CliRun check = run_vst("check " + c);
  EXPECT_EQ(check.status, 0) << check.output;
  EXPECT_NE(check.output.find("3 camera(s) (2 [[camera_path]] view(s))"), std::string::npos) << check.output;
  // vst run --view: the case's cameras, the path's views and the added view.
  const CliRun run = run_vst("run -q --view \"0.3,0.3,0.5:1.9,0.3,0.5\" " + c);
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("is camera 'view1'"), std::string::npos) << run.output;
  for (const char* f :
       {"images/view_f0000.png", "images/walk_000_f0000.png", "images/walk_001_f0000.png", "images/view1_f0000.png"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;
  EXPECT_EQ(count(slurp(metrics), "\"camera\": "), 4u);
  // vst project --view into that folder: only the new view is rendered, its record added (a
  // fresh default name: view1 is recorded), the others kept; no --overwrite needed.
  const auto view_png = fs::last_write_time(d / "out" / "images/view_f0000.png");
  const CliRun add = run_vst("project -q --view \"0.4,0.5,0.5:1.9,0.5,0.4\" " + c);
  ASSERT_EQ(add.status, 0) << add.output;
  EXPECT_NE(add.output.find("is camera 'view2'"), std::string::npos) << add.output;
  EXPECT_TRUE(fs::exists(d / "out" / "images/view2_f0000.exr"));
  EXPECT_EQ(fs::last_write_time(d / "out" / "images/view_f0000.png"), view_png);
  std::string m = slurp(metrics);
  EXPECT_EQ(count(m, "\"camera\": "), 5u) << m;
  EXPECT_NE(m.find("\"camera\": \"view2\""), std::string::npos);
  EXPECT_NE(m.find("\"resolution\": [\n        16,\n        12"), std::string::npos);  // the first camera's
  // Re-rendering a recorded view by name, with its own fov and resolution, replaces its record.
  const CliRun again = run_vst("project -q --view 0.4,0.5,0.5:1.9,0.5,0.5 --view-name view2 --fov 30 --resolution 4x3 " + c);
  ASSERT_EQ(again.status, 0) << again.output;
  m = slurp(metrics);
  EXPECT_EQ(count(m, "\"camera\": "), 5u) << m;
  EXPECT_NE(m.find("\"resolution\": [\n        4,\n        3"), std::string::npos) << m;
  // --camera of a path view: merged likewise.
  const CliRun path = run_vst("project -q --camera walk_001 " + c);
  ASSERT_EQ(path.status, 0) << path.output;
  EXPECT_EQ(count(slurp(metrics), "\"camera\": "), 5u);
  // Bad options: exit 1 naming the option, nothing changed.
  const std::string before = slurp(metrics);
  for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
           {"--view 1,2:3,4,5", "--view"},  // the rest: tests/app/views_test.cpp
           {"--fov 50", "--fov"},
           {"--view 0.4,0.5,0.5:1.9,0.5,0.5 --view-name view", "--view-name"},
           {"--view 5,5,5:1.9,0.5,0.5", "not inside the fluid domain"}}) {
    const CliRun bad = run_vst("project -q " + args + " " + c);
    EXPECT_EQ(bad.status, 1) << args << "\n" << bad.output;
    EXPECT_NE(bad.output.find(needle), std::string::npos) << args << "\n" << bad.output;
    EXPECT_EQ(slurp(metrics), before) << args;
  }
  // A full re-projection still needs --overwrite.
  EXPECT_EQ(run_vst("project -q " + c).status, 5);
  EXPECT_EQ(slurp(metrics), before);
  // A malformed metrics.json: an error naming it, and it is not overwritten.
  write(d / "out" / "metrics.json", "{\"format\": \"vst-metrics\", ");
  const CliRun malformed = run_vst("project -q --view 0.4,0.5,0.5:1.9,0.5,0.5 " + c);
  EXPECT_EQ(malformed.status, 1) << malformed.output;
  EXPECT_NE(malformed.output.find(metrics), std::string::npos) << malformed.output;
  EXPECT_EQ(slurp(metrics), "{\"format\": \"vst-metrics\", ");
  fs::remove_all(d);
}

// -o DIR: every stage reads and writes DIR, relative to the current folder, wherever -o stands
// (before the subcommand, after it, after the case); "-o=DIR" is refused instead of meaning
// the folder "=DIR", and a folder without mesh.h5 says where it looked and where one is.
TEST(Cli, OutputFolderFromEveryPlaceOnTheCommandLine) {
  const fs::path d = temp_dir("output_dir");
  write(d / "case.toml", kViews);
  ASSERT_EQ(run_vst("mesh -q -o rel case.toml", d).status, 0);
  ASSERT_TRUE(fs::exists(d / "rel" / "mesh.h5"));
  EXPECT_FALSE(fs::exists(d / "out"));
  for (const std::string& args :
       {std::string("project -q -o rel case.toml"), std::string("-o rel project -q --overwrite case.toml"),
        std::string("project -q case.toml --output-dir=./rel/ --overwrite")}) {
    const CliRun r = run_vst(args, d);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.output;
  }
  EXPECT_TRUE(fs::exists(d / "rel" / "metrics.json"));
  EXPECT_TRUE(fs::exists(d / "rel" / "images" / "walk_000_f0000.exr"));
  EXPECT_FALSE(fs::exists(d / "out"));
  const CliRun eq = run_vst("project -q -o=rel case.toml", d);
  EXPECT_EQ(eq.status, 1) << eq.output;
  EXPECT_NE(eq.output.find("write -o DIR or --output-dir=DIR"), std::string::npos) << eq.output;
  EXPECT_FALSE(fs::exists(d / "=rel"));
  // The mesh in the case's own folder, -o elsewhere: the message says both.
  ASSERT_EQ(run_vst("mesh -q case.toml", d).status, 0);
  const CliRun other = run_vst("project -q -o elsewhere case.toml", d);
  EXPECT_EQ(other.status, 1) << other.output;
  EXPECT_NE(other.output.find("given by -o (" + (d / "elsewhere").string() + ")"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("output folder " + (d / "out").string() + " holds one"), std::string::npos) << other.output;
  fs::remove_all(d);
}
