// FDS output -> GridField per mesh: values against the README's cell values, obstruction
// masks, unit conversions, the visibility cap, node-to-cell means and time selection.
#include <algorithm>
#include <cmath>

#include "mesh/fds/medium.h"
#include "mesh/fds/plot3d_file.h"
#include "mesh/fds/slice_file.h"
#include "tests/mesh/fds/fds_test_util.h"

namespace vst::mesh::fds {
namespace {

using test::expect_error;
using test::fds_file;
using test::matches_readme;
using Q = MediumSettings::Quantity;

std::size_t count_solid(const GridField& g) { return std::size_t(std::count(g.solid.begin(), g.solid.end(), 1)); }

TEST(FdsMedium, BoxTinySootFromCellCentredSlice) {
  const SmvCase c = read_smv(fds_file("box_tiny", "box_tiny.smv"));
  const auto imports = import_fds_medium(c, {});
  ASSERT_EQ(imports.size(), 1u);
  const MediumImport& imp = imports[0];
  EXPECT_EQ(imp.source, MediumSource::CellCentredSlice);
  EXPECT_EQ(imp.files.front(), fds_file("box_tiny", "box_tiny_1_8.sf"));
  const GridField& g = imp.field;
  EXPECT_EQ(g.quantity, Q::SootDensity);
  EXPECT_EQ(g.nx(), 10);
  EXPECT_EQ(g.hi(), glm::dvec3(1, 1, 1));
  ASSERT_EQ(g.times.size(), 6u);
  // FDS cell (6,6,9) (1-based) is GridField cell (5,5,8); = DEVC SOOT_C at t = 5 s.
  EXPECT_TRUE(matches_readme(g.frames[5][g.index(5, 5, 8)], "8.143232e-05"));
  // BLOCK: nodes 1..3 x 1..3 x 0..2 -> 2 x 2 x 2 cells, masked with value 0.
  EXPECT_EQ(count_solid(g), 8u);
  EXPECT_EQ(g.solid[g.index(1, 2, 1)], 1);
  EXPECT_EQ(g.solid[g.index(3, 2, 1)], 0);
  EXPECT_EQ(g.frames[5][g.index(1, 2, 1)], 0.0);
}

TEST(FdsMedium, SootToExtinctionUsesMassExtinction) {
  const SmvCase c = read_smv(fds_file("box_tiny", "box_tiny.smv"));
  MediumRequest r;
  r.conversion.target = Q::Extinction;
  const GridField g = load_fds_medium(c, r)[0];
  const SliceFile s = read_slice_file(fds_file("box_tiny", "box_tiny_1_8.sf"));
  EXPECT_EQ(g.quantity, Q::Extinction);
  EXPECT_DOUBLE_EQ(g.frames[5][g.index(5, 5, 8)], 8700.0 * double(s.at(5, 6, 6, 9)));
}

TEST(FdsMedium, NodeBasedSliceIsTheMeanOfTheCornerNodes) {
  const SmvCase c = read_smv(fds_file("box_tiny", "box_tiny.smv"));
  MediumRequest r;
  r.quantity = MediumQuantity::Extinction;
  r.conversion.target = Q::Extinction;
  const auto imp = import_fds_medium(c, r)[0];
  EXPECT_EQ(imp.source, MediumSource::NodeSlice);  // box_tiny has ext only as 3D SLCF
  const SliceFile s = read_slice_file(fds_file("box_tiny", "box_tiny_1_9.sf"));
  const int i = 4, j = 6, k = 7;
  double mean = 0;
  for (int d = 0; d < 8; ++d) mean += s.at(5, i + (d & 1), j + ((d >> 1) & 1), k + (d >> 2)) / 8.0;
  EXPECT_NEAR(imp.field.frames[5][imp.field.index(i, j, k)], mean, 1e-15 * mean);
}

TEST(FdsMedium, VisibilityFromPlot3dWithTheCap) {
  const SmvCase c = read_smv(fds_file("box_tiny", "box_tiny.smv"));
  MediumRequest r;
  r.quantity = MediumQuantity::Visibility;
  r.conversion.target = Q::Extinction;
  const auto clear = import_fds_medium(c, r)[0];
  EXPECT_EQ(clear.source, MediumSource::Plot3d);
  ASSERT_EQ(clear.field.times.size(), 2u);
  EXPECT_DOUBLE_EQ(clear.field.times[0], 2.52);
  EXPECT_GT(clear.visibility_capped_values, 0u);
  r.conversion.cap = VisibilityCap::Bound;
  const auto bound = import_fds_medium(c, r)[0];
  const Plot3dSolution q = read_plot3d_solution(fds_file("box_tiny", "box_tiny_1_5p00.q"));
  // A cell whose 8 corner nodes all read S = 30: 0 when clear, 3/30 as the bound.
  bool found = false;
  for (int k = 0; k < 10 && !found; ++k)
    for (int j = 0; j < 10 && !found; ++j)
      for (int i = 0; i < 10 && !found; ++i) {
        bool all_capped = !clear.field.solid[clear.field.index(i, j, k)];
        for (int d = 0; d < 8; ++d)
          all_capped = all_capped &&
              q.q[2][std::size_t(i + (d & 1)) + 11 * (std::size_t(j + ((d >> 1) & 1)) + 11 * std::size_t(k + (d >> 2)))] >=
                  30.0f;
        if (!all_capped) continue;
        found = true;
        EXPECT_EQ(clear.field.frames[1][clear.field.index(i, j, k)], 0.0);
        EXPECT_NEAR(bound.field.frames[1][bound.field.index(i, j, k)], 0.1, 1e-15);
      }
  EXPECT_TRUE(found);
}

TEST(FdsMedium, ConversionFormulas) {
  MediumConversion conv;
  conv.target = Q::Extinction;
  double k = 0;
  ASSERT_TRUE(convert_medium_value(0.5, MediumQuantity::OpticalDensity, conv, k));
  EXPECT_DOUBLE_EQ(k, 0.5 * std::log(10.0));
  ASSERT_TRUE(convert_medium_value(6.0, MediumQuantity::Visibility, conv, k));
  EXPECT_DOUBLE_EQ(k, 0.5);  // K = C/S = 3/6
  EXPECT_FALSE(convert_medium_value(0.0, MediumQuantity::Visibility, conv, k));
  conv.target = Q::SootDensity;
  ASSERT_TRUE(convert_medium_value(0.87, MediumQuantity::Extinction, conv, k));
  EXPECT_DOUBLE_EQ(k, 1e-4);
  EXPECT_EQ(medium_quantity_from_label("SOOT EXTINCTION COEFFICIENT"), MediumQuantity::Extinction);
  EXPECT_EQ(medium_quantity_from_label("extinction  coefficient"), MediumQuantity::Extinction);
  EXPECT_EQ(medium_quantity_from_label("SOOT VISIBILITY"), MediumQuantity::Visibility);
  EXPECT_EQ(medium_quantity_from_label("OPTICAL DENSITY"), MediumQuantity::OpticalDensity);
  EXPECT_FALSE(medium_quantity_from_label("TEMPERATURE").has_value());
}

TEST(FdsMedium, TwoMeshesGiveTwoFieldsWithTheirOwnGrids) {
  const SmvCase c = read_smv(fds_file("two_mesh", "two_mesh.smv"));
  const auto f = load_fds_medium(c, {});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].nx(), 10);
  EXPECT_EQ(f[1].nx(), 20);
  EXPECT_EQ(f[1].lo(), glm::dvec3(1, 0, 0));
  EXPECT_DOUBLE_EQ(f[1].x[1], 1.05);
  // DEVC SOOT_M2 sits in mesh 2 cell (11,11,13), i.e. GridField cell (10,10,12).
  EXPECT_TRUE(matches_readme(f[1].frames.back()[f[1].index(10, 10, 12)], "8.273493e-22"));
  // BEAM, clipped per mesh: mesh 1 cells i 8..9, k 8..9; mesh 2 cells i 0..3, k 16..19.
  EXPECT_EQ(count_solid(f[0]), 2u * 10u * 2u);
  EXPECT_EQ(count_solid(f[1]), 4u * 20u * 4u);
  EXPECT_EQ(f[0].solid[f[0].index(9, 0, 9)], 1);
  EXPECT_EQ(f[1].solid[f[1].index(3, 19, 19)], 1);
  EXPECT_EQ(f[1].solid[f[1].index(4, 19, 19)], 0);
}

TEST(FdsMedium, CorridorEyeHeightRowAtSixtySeconds) {
  const SmvCase c = read_smv(fds_file("corridor_100kw", "corridor_100kw.smv"));
  MediumRequest r;
  r.times = TimeSelection::list({60.0});
  const GridField g = load_fds_medium(c, r)[0];
  ASSERT_EQ(g.times.size(), 1u);
  EXPECT_DOUBLE_EQ(g.times[0], 60.0);
  const char* row[] = {"2.220112e-06", "2.491782e-05", "2.247985e-05", "1.628596e-05", "1.64253e-05",
                       "1.711939e-05", "1.705313e-05", "1.444327e-05", "1.279342e-05"};
  // README cells (i,7,17), i = 6, 11, ..., 46 (1-based) -> GridField (i-1, 6, 16).
  for (int n = 0; n < 9; ++n) EXPECT_TRUE(matches_readme(g.frames[0][g.index(5 + 5 * n, 6, 16)], row[n])) << n;
  EXPECT_EQ(count_solid(g), 258u);
}

TEST(FdsMedium, CorridorObstructionMask) {
  const SmvCase c = read_smv(fds_file("corridor_100kw", "corridor_100kw.smv"));
  const auto mask = solid_cell_mask(c.mesh(1));
  // BEAM 2x12x3 + CABINET 4x4x10 + LUMINAIRE_1/2 2x4x1 each + EXIT_SIGN 1x5x2.
  EXPECT_EQ(std::count(mask.begin(), mask.end(), 1), 72 + 160 + 8 + 8 + 10);
}

TEST(FdsMedium, TimeListPicksNearestFrames) {
  const SmvCase c = read_smv(fds_file("box_tiny", "box_tiny.smv"));
  MediumRequest r;
  r.times = TimeSelection::list({5.0, 2.0});
  const GridField g = load_fds_medium(c, r)[0];
  ASSERT_EQ(g.times.size(), 2u);
  EXPECT_NEAR(g.times[0], 2.0038, 1e-4);  // the file's own time, not the request
  EXPECT_DOUBLE_EQ(g.times[1], 5.0);
}

TEST(FdsMedium, MissingTimeNamesTheRange) {
  const SmvCase c = read_smv(fds_file("box_tiny", "box_tiny.smv"));
  MediumRequest r;
  r.times = TimeSelection::list({2.5});
  const Error e = expect_error([&] { load_fds_medium(c, r); });
  EXPECT_EQ(e.category(), ErrorCategory::InputFile);
  EXPECT_NE(e.message().find("6 frames from 0 s to 5 s"), std::string::npos) << e.what();
  EXPECT_EQ(e.where().file, fds_file("box_tiny", "box_tiny_1_8.sf"));
}

TEST(FdsMedium, InterpolationBlendsTheTwoFramesAround) {
  const SmvCase c = read_smv(fds_file("box_tiny", "box_tiny.smv"));
  MediumRequest r;
  r.times = TimeSelection::list({2.5}, 0.05, true);
  const GridField g = load_fds_medium(c, r)[0];
  ASSERT_EQ(g.times.size(), 1u);
  EXPECT_DOUBLE_EQ(g.times[0], 2.5);
  const SliceFile s = read_slice_file(fds_file("box_tiny", "box_tiny_1_8.sf"));
  const double w = (2.5 - s.times[2]) / (s.times[3] - s.times[2]);
  const double expected = (1 - w) * s.at(2, 6, 6, 9) + w * s.at(3, 6, 6, 9);
  EXPECT_NEAR(g.frames[0][g.index(5, 5, 8)], expected, 1e-15 * expected);
}

TEST(FdsMedium, StepSelection) {
  const SmvCase c = read_smv(fds_file("box_tiny", "box_tiny.smv"));
  MediumRequest r;
  r.times = TimeSelection::every(1.0, 0.1);
  EXPECT_EQ(load_fds_medium(c, r)[0].times.size(), 6u);  // 0, 1.06, 2.00, 3.03, 4.00, 5.00
  r.times = TimeSelection::every(1.0, 0.01);
  EXPECT_EQ(expect_error([&] { load_fds_medium(c, r); }).category(), ErrorCategory::InputFile);
}

TEST(FdsMedium, Smoke3dDensitySource) {
  const SmvCase c = read_smv(fds_file("box_tiny", "box_tiny.smv"));
  MediumRequest r;
  r.source = MediumSource::Smoke3dDensity;
  const auto imp = import_fds_medium(c, r)[0];
  EXPECT_EQ(imp.source, MediumSource::Smoke3dDensity);
  EXPECT_EQ(imp.field.times.size(), 11u);
  double mx = 0;
  for (double v : imp.field.frames.back()) mx = std::max(mx, v);
  EXPECT_GT(mx, 0);
  EXPECT_LE(mx, 1.49423562e-04 * (1 + 1e-9));  // the last frame's max_density
}

TEST(FdsMedium, NoSourceListsWhatThereIs) {
  const SmvCase c = read_smv(fds_file("box_tiny", "box_tiny.smv"));
  MediumRequest r;
  r.quantity = MediumQuantity::Extinction;
  r.source = MediumSource::CellCentredSlice;
  const Error e = expect_error([&] { load_fds_medium(c, r); });
  EXPECT_EQ(e.category(), ErrorCategory::InputFile);
  EXPECT_NE(e.message().find("3D SLCC 'SOOT DENSITY'"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace vst::mesh::fds
