// file_exists: true / false for names the system can look up, vst::Error (never
// std::filesystem_error) for names it cannot — the fuzzer's .smv naming a 300-character file.
#include "core/file_exists.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace fs = std::filesystem;

namespace vst {
namespace {

fs::path temp_file(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("vst_exists_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << "x";
  return p;
}

TEST(FileExists, PresentAndMissingFiles) {
  const fs::path p = temp_file("present");
  EXPECT_TRUE(file_exists(p, {p.string()}));
  EXPECT_TRUE(file_exists(p.parent_path(), {}));
  fs::remove(p);
  EXPECT_FALSE(file_exists(p, {p.string()}));
}

TEST(FileExists, FileUsedAsAFolderIsMissing) {
  const fs::path p = temp_file("not_a_folder");
  EXPECT_FALSE(file_exists(p / "inner.sz", {}));  // ENOTDIR: nothing can be there
  fs::remove(p);
}

TEST(FileExists, NameTooLongIsALocatedError) {
  const fs::path p = fs::temp_directory_path() / std::string(300, 'a');  // NAME_MAX is 255
  try {
    file_exists(p, {"case.toml", 7, 0, "file"}, ErrorCategory::InputFile);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::InputFile);
    EXPECT_EQ(e.where().file, "case.toml");
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(std::string(e.what()).find("cannot look up"), std::string::npos) << e.what();
  }
  EXPECT_THROW(file_exists(p, {}, ErrorCategory::Io), Error);
}

}  // namespace
}  // namespace vst
