// The case file is strict: every mistake names file, line and key.
#include "core/case.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace vst;

namespace {
const std::string kMinimal = R"(schema = 1
[[enclosure]]
min = [0, 0, 0]
max = [2, 1, 1]
)";

// Expects a CaseFile error whose location names `line` and whose text mentions `needle`.
void expect_case_error(const std::string& text, int line, const std::string& needle,
                       const std::vector<std::string>& overrides = {}) {
  try {
    parse_case(text, "bad.toml", overrides);
    FAIL() << "accepted: " << text;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.toml"), std::string::npos) << msg;
    if (line > 0) {
      EXPECT_NE(msg.find("bad.toml:" + std::to_string(line)), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  }
}
}  // namespace

TEST(Case, MinimalCaseGetsDefaults) {
  const Case c = parse_case(kMinimal, "ok.toml");
  ASSERT_EQ(c.enclosures.size(), 1u);
  EXPECT_EQ(c.enclosures[0].hi.x, 2.0);
  EXPECT_DOUBLE_EQ(c.mesh.patch_size, 0.5);
  ASSERT_EQ(c.materials.size(), 1u);  // the implicit "default" material
  EXPECT_EQ(c.materials[0].name, "default");
  EXPECT_EQ(c.medium.type, MediumSettings::Type::None);
}

TEST(Case, ReferenceCorridorParses) {
  const Case c = load_case(std::filesystem::path(VST_SOURCE_DIR) / "cases/corridor/case.toml");
  EXPECT_EQ(c.obstructions.size(), 4u);
  EXPECT_EQ(c.surfaces.size(), 4u);
  EXPECT_EQ(c.lights.size(), 1u);
  EXPECT_EQ(c.medium.type, MediumSettings::Type::Homogeneous);
  EXPECT_DOUBLE_EQ(c.medium.value * c.medium.mass_extinction, 4e-5 * 8700);
  EXPECT_TRUE(c.materials[c.material_index("opening")].open);
  for (const auto& f : c.input_files()) EXPECT_TRUE(std::filesystem::exists(f)) << f;
}

TEST(Case, MalformedTomlNamesLine) { expect_case_error("schema = 1\n[mesh\n", 2, "error"); }

TEST(Case, UnknownKeyIsRejected) {
  expect_case_error(kMinimal + "[mesh]\npatch_sise = 0.3\n", 6, "unknown key 'patch_sise'");
  expect_case_error("schema = 1\ncolour = 3\n" + kMinimal.substr(11), 2, "unknown key 'colour'");
}

TEST(Case, NegativeAndNonFiniteValuesAreRejected) {
  expect_case_error(kMinimal + "[mesh]\nmax_tet_volume = -0.1\n", 6, "mesh.max_tet_volume");
  expect_case_error(kMinimal + "[mesh]\npatch_size = nan\n", 6, "finite");
  expect_case_error(kMinimal + "[medium]\ntype = \"homogeneous\"\nvalue = -1e-5\n", 7, "medium.value");
  expect_case_error(kMinimal + "[medium]\ntype = \"homogeneous\"\nvalue = inf\n", 7, "finite");
}

TEST(Case, ReflectanceAboveOneIsRejected) {
  expect_case_error(kMinimal + "[[material]]\nname = \"m\"\nreflectance = [0.5, 1.2, 0.5]\n", 7, "[0, 1]");
}

TEST(Case, WrongTypesAreRejected) {
  expect_case_error(kMinimal + "[mesh]\npatch_size = \"big\"\n", 6, "expected a number");
  expect_case_error("schema = 1\n[[enclosure]]\nmin = [0, 0]\nmax = [1, 1, 1]\n", 3, "3 numbers");
}

TEST(Case, GeometryIsChecked) {
  expect_case_error("schema = 1\n[[enclosure]]\nmin = [0, 0, 0]\nmax = [1, 0, 1]\n", 0, "extent");
  expect_case_error("schema = 1\n", 0, "enclosure");
  expect_case_error(kMinimal + "[[surface]]\nmin = [0, 0, 0]\nmax = [0, 1, 1]\nmaterial = \"nowhere\"\n", 0,
                    "no [[material]] named 'nowhere'");
  expect_case_error(kMinimal + "[[surface]]\nmin = [0, 0, 0]\nmax = [1, 1, 1]\nmaterial = \"default\"\n", 7,
                    "zero extent");
}

TEST(Case, MissingFilesAreRejected) {
  expect_case_error(kMinimal + "[[geometry]]\nfile = \"nothere.obj\"\n", 6, "not found");
  expect_case_error(kMinimal + "[[geometry]]\nfile = \"mesh.xyz\"\n", 6, "unsupported");
  expect_case_error(kMinimal + "[medium]\ntype = \"grid\"\nfile = \"missing.h5\"\n", 7, "not found");
}

TEST(Case, SchemaIsRequired) {
  expect_case_error(kMinimal.substr(11), 0, "schema");
  expect_case_error("schema = 2\n" + kMinimal.substr(11), 1, "schema = 1");
}

TEST(Case, KeysThatDoNotApplyAreRejected) {
  // A point light has no cone: a key that does nothing is an error, not a silent no-op.
  expect_case_error(kMinimal + "[[light]]\nposition = [1, 0.5, 0.5]\nintensity = 10\ncone_angle = 20\n", 8,
                    "unknown key 'cone_angle'");
}

TEST(Case, DuplicateNamesAreRejected) {
  expect_case_error(kMinimal + "[[material]]\nname = \"a\"\n[[material]]\nname = \"a\"\n", 0, "duplicate material");
}

TEST(Case, OverridesReplaceValuesBeforeValidation) {
  const std::string with_stone = kMinimal + "[[material]]\nname = \"stone\"\n";
  const Case c = parse_case(with_stone, "ok.toml", {"mesh.patch_size=0.25", "enclosure.0.material=\"stone\"",
                                                    "title=corridor"});
  EXPECT_DOUBLE_EQ(c.mesh.patch_size, 0.25);
  EXPECT_EQ(c.title, "corridor");
  EXPECT_EQ(c.enclosures[0].material, "stone");
  // An override is validated like the file: an undefined material is still an error.
  expect_case_error(kMinimal, 0, "no [[material]] named 'granite'", {"enclosure.0.material=granite"});
}

TEST(Case, OverrideOfUnknownKeyIsRejected) {
  expect_case_error(kMinimal, 0, "unknown key 'patch_sise'", {"mesh.patch_sise=0.25"});
  expect_case_error(kMinimal, 0, "> 0", {"mesh.patch_size=-1"});
}
