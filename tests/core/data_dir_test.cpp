// Shipped-data look-up (core/data_dir.h): $VST_DATA_DIR alone when set, then the installed
// share/vst beside the executable, then the build tree's folder.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

#include "core/data_dir.h"
#include "core/error.h"

namespace vst {
namespace {
namespace fs = std::filesystem;

class DataDir : public testing::Test {
protected:
  void SetUp() override {
    unsetenv("VST_DATA_DIR");
    name = "vst_data_dir_test_" + std::to_string(::getpid()) + ".csv";
    tree = fs::temp_directory_path() / ("vst_data_tree_" + std::to_string(::getpid()));
    fs::create_directories(tree);
    std::ofstream(tree / name) << "x\n";
  }
  void TearDown() override {
    unsetenv("VST_DATA_DIR");
    fs::remove_all(tree);
    if (!installed.empty()) {
      fs::remove(installed);
      std::error_code ec;  // the folders this test made, if nothing else is in them
      fs::remove(installed.parent_path(), ec);
      fs::remove(installed.parent_path().parent_path(), ec);
    }
  }
  std::string name;
  fs::path tree, installed;
};

TEST_F(DataDir, BuildTreeIsTheLastResort) { EXPECT_EQ(find_data_file(name, tree), tree / name); }

TEST_F(DataDir, InstalledLayoutBesideTheExecutableComesFirst) {
  // This test binary is <prefix>/<dir>/exe: an installed copy lives in <prefix>/share/vst.
  const fs::path exe = executable_path();
  ASSERT_FALSE(exe.empty());
  const fs::path share = exe.parent_path().parent_path() / "share" / "vst";
  fs::create_directories(share);
  installed = share / name;
  std::ofstream(installed) << "x\n";
  EXPECT_EQ(find_data_file(name, tree), installed);
}

TEST_F(DataDir, EnvironmentOverridesAndMustHoldTheFile) {
  const fs::path env = tree / "env";
  fs::create_directories(env);
  setenv("VST_DATA_DIR", env.c_str(), 1);
  try {
    find_data_file(name, tree);  // the build tree has it, but an explicit setting is not second-guessed
    FAIL() << "a VST_DATA_DIR without the file was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::InputFile);
    EXPECT_NE(std::string(e.what()).find("VST_DATA_DIR"), std::string::npos) << e.what();
  }
  std::ofstream(env / name) << "x\n";
  EXPECT_EQ(find_data_file(name, tree), env / name);
}

TEST_F(DataDir, MissingEverywhereNamesThePlacesLookedIn) {
  try {
    find_data_file("no_such_file.csv", tree);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::InputFile);
    EXPECT_NE(std::string(e.what()).find((tree / "no_such_file.csv").string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vst
