// The validation report (validation/report.h): a small manifest of real comparisons (the point
// source, 0.1 s a row) run into a temporary folder. Checked: the per-comparison tables and
// plots, the slow flag, and that a failing run leaves the previous report untouched.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "core/error.h"
#include "validation/report.h"
#include "validation/validate.h"

namespace vst::validation {
namespace {
namespace fs = std::filesystem;

const std::string kCase = std::string(VST_SOURCE_DIR) + "/validation/cases/point_source/case.toml";

std::string comparison(const std::string& name, const std::string& settings, const std::string& extra = "") {
  return "[[comparison]]\nname = \"" + name + "\"\ncase = \"" + kCase +
      "\"\nevaluator = \"sensor_point_light\"\nquantity = \"E on the grid\"\nreference = \"I cos / r^2\"\n"
      "source = \"inverse-square law\"\nmetric = \"max_rel_error\"\ntolerance = 1e-9\nsettings = " +
      settings + "\n" + extra + "\n";
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Report : public testing::Test {
protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("vst_report_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path manifest(const std::string& body) {
    const fs::path m = dir / "manifest.toml";
    std::ofstream(m) << "schema = 1\n" << body;
    return m;
  }
  fs::path dir;
};

TEST_F(Report, TablesPlotsAndTheSlowFlag) {
  const fs::path m = manifest(
      comparison("vacuum", "[\"medium.value=0 mesh.max_tet_volume=0.5\", \"medium.value=0 mesh.max_tet_volume=0.2\"]") +
      comparison("single", "[\"medium.value=0\"]") + comparison("heavy", "[\"medium.value=0\"]", "slow = true"));
  const auto rows = run_report(m, {}, false);
  ASSERT_EQ(rows.size(), 3u);  // "heavy" left out
  const std::string md = read(dir / "report.md");
  EXPECT_NE(md.find("## vacuum"), std::string::npos);
  EXPECT_NE(md.find("## single"), std::string::npos);
  EXPECT_EQ(md.find("## heavy"), std::string::npos);
  EXPECT_NE(md.find("`heavy`"), std::string::npos) << "the skipped slow comparison is named";
  EXPECT_NE(md.find("3 of 3 rows pass"), std::string::npos) << md;
  EXPECT_NE(md.find("| `medium.value=0 mesh.max_tet_volume=0.2` |"), std::string::npos);
  EXPECT_NE(md.find("- reference: I cos / r^2"), std::string::npos);
  EXPECT_NE(md.find("- source: inverse-square law"), std::string::npos);
  // A plot for the two-setting comparison only; it is an RGB PNG.
  EXPECT_NE(md.find("(report/vacuum.png)"), std::string::npos);
  EXPECT_EQ(md.find("(report/single.png)"), std::string::npos);
  ASSERT_TRUE(fs::exists(dir / "report" / "vacuum.png"));
  EXPECT_FALSE(fs::exists(dir / "report" / "single.png"));
  auto in = OIIO::ImageInput::open((dir / "report" / "vacuum.png").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().nchannels, 3);
  EXPECT_EQ(in->spec().width, 800);
  in->close();

  const auto all = run_report(m, {}, true);
  EXPECT_EQ(all.size(), 4u);
  EXPECT_NE(read(dir / "report.md").find("## heavy"), std::string::npos);
}

// slow_settings: the costly end of a study runs only with --slow or when the comparison is named.
TEST_F(Report, SlowSettingsRunOnlyWhenAskedFor) {
  const fs::path m = manifest(comparison("vacuum", "[\"medium.value=0 mesh.max_tet_volume=0.5\"]",
                                         "slow_settings = [\"medium.value=0 mesh.max_tet_volume=0.2\"]") +
                              comparison("only_slow", "[]", "slow_settings = [\"medium.value=0\"]"));
  std::vector<std::string> skipped;
  const auto quick = run_manifest(m, {}, false, &skipped);
  ASSERT_EQ(quick.size(), 1u);
  EXPECT_EQ(quick[0].setting, "medium.value=0 mesh.max_tet_volume=0.5");
  EXPECT_FALSE(quick[0].slow);
  ASSERT_EQ(skipped.size(), 2u);
  EXPECT_EQ(skipped[0], "vacuum (medium.value=0 mesh.max_tet_volume=0.2)");
  EXPECT_EQ(skipped[1], "only_slow (medium.value=0)");

  const auto all = run_manifest(m, {}, true, nullptr);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_TRUE(all[1].slow) << "a slow setting's row is marked slow";
  EXPECT_EQ(all[2].comparison, "only_slow");

  const auto named = run_manifest(m, {"vacuum"}, false, nullptr);
  EXPECT_EQ(named.size(), 2u) << "naming a comparison runs its slow settings too";
}

TEST_F(Report, AFailingRowLeavesThePreviousReport) {
  const fs::path m = manifest(comparison("vacuum", "[\"medium.value=0\", \"medium.value=0 mesh.max_tet_volume=0.2\"]"));
  run_report(m, {}, false);
  const std::string before = read(dir / "report.md");
  ASSERT_FALSE(before.empty());
  // Second row names a key no case has: the run throws after the first row ran.
  manifest(comparison("vacuum", "[\"medium.value=0\", \"mesh.no_such_key=1\"]"));
  EXPECT_THROW(run_report(m, {}, false), Error);
  EXPECT_EQ(read(dir / "report.md"), before);
  // An unknown comparison key is refused before anything runs.
  manifest(comparison("vacuum", "[\"medium.value=0\"]", "slowly = true"));
  try {
    run_report(m, {}, false);
    FAIL() << "unknown key accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::CaseFile);
    EXPECT_NE(std::string(e.what()).find("slowly"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(dir / "report.md"), before);
}

Row row(const std::string& name, double seconds, double error, bool pass, bool main = false) {
  Row r;
  r.comparison = name;
  r.setting = "s" + std::to_string(seconds);
  r.metric = "max_rel_error";
  r.seconds = seconds, r.error = error, r.tolerance = 1e-2, r.pass = pass, r.main_plot = main;
  return r;
}

TEST(ReportText, MainPlotChoiceAndFailures) {
  std::vector<Row> rows{row("a", 1, 1e-3, true), row("a", 2, 5e-4, true),  row("a", 3, 2e-4, true),
                        row("b", 1, 1e-3, true), row("b", 2, 2e-2, false), row("c", 1, 0, true)};
  auto groups = group_rows(rows);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[1].rows.size(), 2u);
  // No mark, no default names: the comparisons with >= 3 settings.
  EXPECT_EQ(main_plot_comparisons(groups), std::vector<std::string>{"a"});
  rows[3].main_plot = rows[4].main_plot = true;  // the manifest's mark wins
  groups = group_rows(rows);
  EXPECT_EQ(main_plot_comparisons(groups), std::vector<std::string>{"b"});
  const std::string md = report_markdown(groups, {}, {"b"});
  EXPECT_NE(md.find("5 of 6 rows pass"), std::string::npos);
  EXPECT_NE(md.find("**FAIL**"), std::string::npos);
  EXPECT_NE(md.find("report/main_error_vs_time.png"), std::string::npos);
  EXPECT_EQ(plot_file_name("a b/c"), "a_b_c.png");
}

}  // namespace
}  // namespace vst::validation
