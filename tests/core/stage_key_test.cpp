// Stage keys (core/stage_key.h): what the case states, -D overrides included, spelled the same
// whatever the spelling of a number; tables a stage leaves out drop out whole; a key survives
// its text form; differences are named with both values.
#include "core/stage_key.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/case.h"
#include "core/error.h"

namespace vst {
namespace {

const std::string kCase = R"(schema = 1
title = "box"
[[enclosure]]
min = [0, 0, 0]
max = [2, 1, 1]
[[light]]
type = "point"
position = [1, 0.5, 0.9]
intensity = 100
[[camera]]
name = "view"
position = [0.2, 0.5, 0.5]
look_at = [2, 0.5, 0.5]
[solver]
tolerance = 1e-6
)";

TEST(StageKey, StatesWhatTheFileAndTheOverridesSay) {
  const Case c = parse_case(kCase, "box.toml", {"solver.tolerance=1e-8", "mesh.patch_size=0.25"});
  EXPECT_EQ(c.stated.at("solver.tolerance"), "1e-08");  // the override wins
  EXPECT_EQ(c.stated.at("mesh.patch_size"), "0.25");    // a table the file lacks
  EXPECT_EQ(c.stated.at("light.0.position"), "[1, 0.5, 0.9]");
  EXPECT_EQ(c.stated.at("camera.0.name"), "\"view\"");
  EXPECT_EQ(c.stated.at("title"), "\"box\"");
  EXPECT_FALSE(c.stated.contains("mesh.max_tet_volume"));  // a default is not stated
  // 100 and 100.0 are one value: one key.
  const Case f = parse_case(kCase, "box.toml", {"light.0.intensity=100.0"});
  EXPECT_EQ(f.stated.at("light.0.intensity"), c.stated.at("light.0.intensity"));
  EXPECT_NE(parse_case(kCase, "box.toml", {"light.0.intensity=100.5"}).stated.at("light.0.intensity"),
            c.stated.at("light.0.intensity"));
}

TEST(StageKey, LeftOutTablesDropOutWhole) {
  const Case c = parse_case(kCase, "box.toml",
                            {"medium.type=\"homogeneous\"", "medium.value=1e-5", "medium.albedo=0.4", "medium.asymmetry=0.2"});
  const StageKey k = stated_keys(c, {"camera", "title", "medium.asymmetry", "medium.alb"});
  EXPECT_FALSE(k.contains("camera.0.name"));
  EXPECT_FALSE(k.contains("camera.0.position"));
  EXPECT_FALSE(k.contains("title"));
  EXPECT_FALSE(k.contains("medium.asymmetry"));
  EXPECT_TRUE(k.contains("medium.albedo"));  // "medium.alb" names no key, and is no table of it
  EXPECT_TRUE(k.contains("light.0.intensity"));
  EXPECT_TRUE(k.contains("schema"));
  // "*": any one component.
  const StageKey m = stated_keys(c, {"light.*.intensity"});
  EXPECT_FALSE(m.contains("light.0.intensity"));
  EXPECT_TRUE(m.contains("light.0.position"));
}

TEST(StageKey, TextRoundTripAndDifferences) {
  const StageKey a{{"solver.tolerance", "1e-06"}, {"light.0.intensity", "100"}, {"title", "\"a = b\""}};
  EXPECT_EQ(parse_stage_key(to_text(a)), a);
  EXPECT_EQ(describe_differences(a, a), "");
  StageKey b = a;
  b["solver.tolerance"] = "1e-08";
  b.erase("light.0.intensity");
  b["medium.albedo"] = "0.4";
  EXPECT_EQ(describe_differences(a, b),
            "medium.albedo (not set before, 0.4 now), solver.tolerance (1e-06 before, 1e-08 now), light.0.intensity "
            "(100 before, not set now)");
  EXPECT_EQ(describe_differences(a, b, 1), "medium.albedo (not set before, 0.4 now) and 2 more");
  // A damaged line is a key of its own: it never makes two different keys compare equal.
  EXPECT_NE(describe_differences(parse_stage_key(to_text(a) + "garbage\n"), a), "");
}

TEST(StageKey, FileHashFollowsTheBytes) {
  const auto p = std::filesystem::temp_directory_path() / ("vst_stage_key_" + std::to_string(::getpid()));
  std::ofstream(p) << "abc";
  const std::string h = file_hash(p);
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos) << h;
  std::ofstream(p) << "abd";
  EXPECT_NE(file_hash(p), h);
  std::ofstream(p) << "abc";
  EXPECT_EQ(file_hash(p), h);
  std::filesystem::remove(p);
  EXPECT_THROW(file_hash(p), Error);
}

}  // namespace
}  // namespace vst
