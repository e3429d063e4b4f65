// An FDS run as a case: its meshes, OBSTs (at the grid indices), OPEN vents and rules become
// boxes and regions; the medium comes per FDS mesh with common times.
#include "mesh/fds/fds_case.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "tests/mesh/fds/fds_test_util.h"

namespace vst::mesh::fds {
namespace {

Case fds_case(const std::string& name, const std::string& extra) {
  const std::string smv = test::fds_file(name, name + ".smv");
  std::string text = "schema = 1\n[fds]\nfile = \"" + smv + "\"\nmaterial = \"wall\"\n" + extra +
      "\n[[material]]\nname = \"wall\"\n[[material]]\nname = \"sign\"\nluminance = 100.0\n";
  return parse_case(text, "fds.toml");
}

const Box* find_box(const std::vector<Box>& boxes, const std::string& name) {
  for (const Box& b : boxes)
    if (b.name == name) return &b;
  return nullptr;
}

TEST(FdsCase, CorridorGeometryFromGridIndicesVentsAndRules) {
  Case c = fds_case("corridor_100kw", "[[fds.rule]]\nobstruction = \"EXIT_SIGN\"\nface = \"-x\"\nmaterial = \"sign\"\n");
  std::vector<std::string> notes;
  resolve_fds_case(c, &notes);
  ASSERT_EQ(c.enclosures.size(), 1u);
  EXPECT_EQ(c.enclosures[0].hi, glm::dvec3(5.0, 1.2, 2.4));
  ASSERT_EQ(c.obstructions.size(), 5u);  // BEAM, CABINET, LUMINAIRE_1, LUMINAIRE_2, EXIT_SIGN
  const Box* sign = find_box(c.obstructions, "EXIT_SIGN");
  ASSERT_TRUE(sign);
  EXPECT_NEAR(sign->lo.x, 4.9, 1e-6);
  EXPECT_NEAR(sign->hi.z, 2.3, 1e-6);
  EXPECT_EQ(sign->material, "wall");  // the face rule leaves the housing alone
  // The sign face, XMIN open end and DOORWAY: three regions; openings get a black open material.
  ASSERT_EQ(c.surfaces.size(), 3u);
  EXPECT_EQ(c.surfaces[0].name, "EXIT_SIGN -x");
  EXPECT_NEAR(c.surfaces[0].lo.x, 4.9, 1e-6);
  EXPECT_NEAR(c.surfaces[0].hi.x, 4.9, 1e-6);
  EXPECT_EQ(c.surfaces[0].material, "sign");
  int openings = 0;
  for (const auto& s : c.surfaces) openings += s.material == "fds_open";
  EXPECT_EQ(openings, 2);
  ASSERT_GE(c.material_index("fds_open"), 0);
  EXPECT_TRUE(c.materials[std::size_t(c.material_index("fds_open"))].open);
}

TEST(FdsCase, UnknownObstructionIdIsACaseErrorListingTheIds) {
  Case c = fds_case("corridor_100kw", "[[fds.rule]]\nobstruction = \"NOPE\"\nmaterial = \"sign\"\n");
  try {
    resolve_fds_case(c);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::CaseFile);
    EXPECT_NE(e.message().find("CABINET"), std::string::npos) << e.message();
  }
}

TEST(FdsCase, TwoMeshesTwoEnclosuresAndAStraddlingBeamInTwoPieces) {
  Case c = fds_case("two_mesh", "");
  resolve_fds_case(c);
  ASSERT_EQ(c.enclosures.size(), 2u);
  EXPECT_EQ(c.enclosures[0].hi.x, c.enclosures[1].lo.x);  // they meet at x = 1
  int beams = 0;
  for (const Box& b : c.obstructions) beams += b.name == "BEAM";
  EXPECT_EQ(beams, 2);
  int openings = 0;
  for (const auto& s : c.surfaces) openings += s.material == "fds_open";
  EXPECT_EQ(openings, 1);  // XMAX only: mesh 1's x = 1 face abuts mesh 2
}

TEST(FdsCase, MediumOnePerMeshSameTimes) {
  const std::string smv = test::fds_file("two_mesh", "two_mesh.smv");
  Case c = parse_case("schema = 1\n[fds]\nfile = \"" + smv + "\"\n[medium]\ntype = \"fds\"\nfile = \"" + smv +
                          "\"\nquantity = \"soot_density\"\nframes = [0.0, 5.0]\n",
                      "fds.toml");
  const auto fields = fds_medium_fields(c);
  ASSERT_EQ(fields.size(), 2u);
  EXPECT_EQ(fields[0].times, fields[1].times);
  ASSERT_EQ(fields[0].times.size(), 2u);
  EXPECT_EQ(fields[0].nx(), 10);
  EXPECT_EQ(fields[1].nx(), 20);
}

}  // namespace
}  // namespace vst::mesh::fds
