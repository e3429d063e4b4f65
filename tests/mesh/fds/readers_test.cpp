// Binary readers (.sf, .s3d/.s3dd/.sz, .q/.xyz, .bf) against ../shared/fds/README.md's
// "Reference values for checking a reader": frame counts, shapes, min/max and point values.
#include <algorithm>
#include <filesystem>
#include <numeric>

#include "mesh/fds/boundary_file.h"
#include "mesh/fds/plot3d_file.h"
#include "mesh/fds/slice_file.h"
#include "mesh/fds/smoke3d_file.h"
#include "tests/mesh/fds/fds_test_util.h"

namespace vst::mesh::fds {
namespace {

using test::fds_file;
using test::matches_readme;

struct Range {
  double lo = 1e300, hi = -1e300;
};
template <class Frames>
Range range_of(const Frames& frames) {
  Range r;
  for (const auto& f : frames)
    for (auto v : f) {
      r.lo = std::min(r.lo, double(v));
      r.hi = std::max(r.hi, double(v));
    }
  return r;
}
template <class V>
Range range_one(const V& v) {
  return range_of(std::vector<V>{v});
}
template <class V>
double sum_of(const V& v) {
  double s = 0;
  for (auto x : v) s += double(x);
  return s;
}

TEST(FdsSlice, BoxTinyNodePlaneSoot) {
  const std::string path = fds_file("box_tiny", "box_tiny_1_1.sf");
  EXPECT_EQ(std::filesystem::file_size(path), 5690u);
  const SliceFile s = read_slice_file(path);
  EXPECT_EQ(s.label, "SOOT DENSITY");
  EXPECT_EQ(s.short_label, "rho_C");
  EXPECT_EQ(s.units, "kg/m3");
  EXPECT_EQ(s.ijk, (std::array<int, 6>{0, 10, 5, 5, 0, 10}));
  ASSERT_EQ(s.times.size(), 11u);
  EXPECT_EQ(s.ni() * s.nj() * s.nk(), 121);
  const double times[] = {0, 0.64, 1.06, 1.50, 2.00, 2.52, 3.03, 3.54, 4.00, 4.51, 5.00};
  for (int f = 0; f < 11; ++f) EXPECT_NEAR(s.times[f], times[f], 0.005);
  const Range r = range_of(s.frames);
  EXPECT_TRUE(matches_readme(r.lo, "0"));
  EXPECT_TRUE(matches_readme(r.hi, "1.787175e-04"));
  const Range at_252 = range_one(s.frames[5]);
  EXPECT_EQ(at_252.hi, r.hi);
  EXPECT_TRUE(matches_readme(sum_of(s.frames.back()), "5.426033e-03"));
}

TEST(FdsSlice, BoxTinyVisibilityAndCellCentredPlane) {
  const Range vis = range_of(read_slice_file(fds_file("box_tiny", "box_tiny_1_3.sf")).frames);
  EXPECT_TRUE(matches_readme(vis.lo, "1.938437"));
  EXPECT_TRUE(matches_readme(vis.hi, "30"));
  const SliceFile cc = read_slice_file(fds_file("box_tiny", "box_tiny_1_7.sf"));
  EXPECT_EQ(cc.ijk, (std::array<int, 6>{0, 10, 6, 6, 0, 10}));
  const Range ext = range_of(cc.frames);
  EXPECT_TRUE(matches_readme(ext.lo, "0"));
  EXPECT_TRUE(matches_readme(ext.hi, "1.703924"));
}

TEST(FdsSlice, BoxTiny3dCellCentredAndNodeBased) {
  const SliceFile cc = read_slice_file(fds_file("box_tiny", "box_tiny_1_8.sf"));
  ASSERT_EQ(cc.times.size(), 6u);
  EXPECT_EQ(cc.values_per_frame(), 1331u);
  EXPECT_TRUE(matches_readme(range_of(cc.frames).hi, "1.876313e-04"));
  EXPECT_DOUBLE_EQ(cc.times.back(), 5.0);
  EXPECT_TRUE(matches_readme(cc.at(5, 6, 6, 9), "8.143232e-05"));  // = DEVC SOOT_C at t=5
  const SliceFile node = read_slice_file(fds_file("box_tiny", "box_tiny_1_9.sf"));
  EXPECT_TRUE(matches_readme(range_of(node.frames).hi, "1.472519"));
  EXPECT_TRUE(matches_readme(sum_of(node.frames.back()), "400.4993"));
}

TEST(FdsSlice, SkippedFramesKeepTimes) {
  const SliceFile s = read_slice_file(fds_file("box_tiny", "box_tiny_1_8.sf"), {5});
  ASSERT_EQ(s.times.size(), 6u);
  EXPECT_TRUE(s.frames[0].empty());
  EXPECT_TRUE(matches_readme(s.at(5, 6, 6, 9), "8.143232e-05"));
}

TEST(FdsSlice, TwoMeshMaxima) {
  EXPECT_TRUE(matches_readme(range_of(read_slice_file(fds_file("two_mesh", "two_mesh_1_7.sf")).frames).hi, "2.17928e-04"));
  const SliceFile fine = read_slice_file(fds_file("two_mesh", "two_mesh_2_7.sf"));
  EXPECT_EQ(fine.values_per_frame(), 21u * 21u * 21u);
  EXPECT_TRUE(matches_readme(range_of(fine.frames).hi, "8.040389e-05"));
  EXPECT_TRUE(matches_readme(fine.at(fine.times.size() - 1, 11, 11, 13), "8.273493e-22"));  // = DEVC SOOT_M2
  const SliceFile p1 = read_slice_file(fds_file("two_mesh", "two_mesh_1_4.sf"));
  EXPECT_EQ(p1.values_per_frame(), 121u);
  EXPECT_TRUE(matches_readme(range_of(p1.frames).hi, "1.18897e-04"));
  const SliceFile p2 = read_slice_file(fds_file("two_mesh", "two_mesh_2_4.sf"));
  EXPECT_EQ(p2.values_per_frame(), 441u);
  EXPECT_TRUE(matches_readme(range_of(p2.frames).hi, "4.38439e-05"));
}

TEST(FdsSlice, CorridorSlices) {
  const SliceFile ext = read_slice_file(fds_file("corridor_100kw", "corridor_100kw_1_2.sf"));
  ASSERT_EQ(ext.times.size(), 31u);
  EXPECT_EQ(ext.values_per_frame(), 51u * 25u);
  EXPECT_TRUE(matches_readme(range_of(ext.frames).hi, "0.8215875"));
  EXPECT_TRUE(matches_readme(range_one(ext.frames.back()).hi, "0.6713236"));
  EXPECT_TRUE(matches_readme(range_of(read_slice_file(fds_file("corridor_100kw", "corridor_100kw_1_4.sf")).frames).hi,
                             "4.82783e-05"));
  EXPECT_TRUE(
      matches_readme(range_of(read_slice_file(fds_file("corridor_100kw", "corridor_100kw_1_5.sf")).frames).hi, "0.4200212"));
  EXPECT_TRUE(
      matches_readme(range_of(read_slice_file(fds_file("corridor_100kw", "corridor_100kw_1_6.sf")).frames).lo, "7.208379"));
  const Range t = range_of(read_slice_file(fds_file("corridor_100kw", "corridor_100kw_1_7.sf")).frames);
  EXPECT_TRUE(matches_readme(t.lo, "20"));
  EXPECT_TRUE(matches_readme(t.hi, "746.9509"));
  const SliceFile soot = read_slice_file(fds_file("corridor_100kw", "corridor_100kw_1_8.sf"));
  ASSERT_EQ(soot.times.size(), 13u);
  EXPECT_EQ(soot.values_per_frame(), 51u * 13u * 25u);
  EXPECT_TRUE(matches_readme(range_of(soot.frames).hi, "1.215683e-04"));
  const char* row[] = {"2.220112e-06", "2.491782e-05", "2.247985e-05", "1.628596e-05", "1.64253e-05",
                       "1.711939e-05", "1.705313e-05", "1.444327e-05", "1.279342e-05"};
  for (int n = 0; n < 9; ++n) EXPECT_TRUE(matches_readme(soot.at(12, 6 + 5 * n, 7, 17), row[n])) << "i = " << 6 + 5 * n;
  EXPECT_TRUE(
      matches_readme(range_of(read_slice_file(fds_file("corridor_100kw", "corridor_100kw_1_9.sf")).frames).hi, "0.8620327"));
}

TEST(FdsSlice, RadiationCaseCellValuesAndRanges) {
  const char* files[] = {"corridor_100kw_rad_1_1.sf", "corridor_100kw_rad_1_2.sf", "corridor_100kw_rad_1_3.sf",
                         "corridor_100kw_rad_1_4.sf"};
  const char* at_t0[] = {"20", "0.108651", "1.67501", "0"};
  const char* at_t10[] = {"43.5446", "0.150689", "2.65366", "8.52044e-06"};
  const char* at_t30[] = {"57.7472", "0.156195", "2.87437", "1.27493e-05"};
  const char* lo30[] = {"20", "0", "1.675", nullptr};
  const char* hi30[] = {"822.1", "0.8146", "178.7", nullptr};
  for (int q = 0; q < 4; ++q) {
    const SliceFile s = read_slice_file(fds_file("corridor_100kw_rad", files[q]));
    ASSERT_EQ(s.times.size(), 4u);
    EXPECT_TRUE(matches_readme(s.at(0, 21, 7, 17), at_t0[q])) << files[q];
    EXPECT_TRUE(matches_readme(s.at(1, 21, 7, 17), at_t10[q])) << files[q];
    EXPECT_TRUE(matches_readme(s.at(3, 21, 7, 17), at_t30[q])) << files[q];
    if (!lo30[q]) continue;
    Range r;  // real cells only: index 0 is the ghost layer
    for (int k = 1; k <= 24; ++k)
      for (int j = 1; j <= 12; ++j)
        for (int i = 1; i <= 50; ++i) {
          r.lo = std::min(r.lo, double(s.at(3, i, j, k)));
          r.hi = std::max(r.hi, double(s.at(3, i, j, k)));
        }
    EXPECT_TRUE(matches_readme(r.lo, lo30[q])) << files[q];
    EXPECT_TRUE(matches_readme(r.hi, hi30[q])) << files[q];
  }
}

TEST(FdsSmoke3d, BoxTinySootOpacityAndDensityBytes) {
  const Smoke3dFile s = read_smoke3d_file(fds_file("box_tiny", "box_tiny_1_1.s3d"));
  ASSERT_EQ(s.times.size(), 11u);
  EXPECT_EQ(s.nodes, (std::array<int, 3>{11, 11, 11}));
  std::uint8_t mx = 0;
  for (const auto& f : s.frames) mx = std::max(mx, *std::max_element(f.begin(), f.end()));
  EXPECT_EQ(mx, 37);
  const auto& last = s.frames.back();
  EXPECT_EQ(std::accumulate(last.begin(), last.end(), 0L), 7494);
  EXPECT_EQ(std::count_if(last.begin(), last.end(), [](auto b) { return b != 0; }), 1026);
  EXPECT_EQ(last[5 + 11 * (5 + 11 * 8)], 22);

  const Smoke3dFile d = read_smoke3d_file(fds_file("box_tiny", "box_tiny_1_1.s3dd"));
  mx = 0;
  for (const auto& f : d.frames) mx = std::max(mx, *std::max_element(f.begin(), f.end()));
  EXPECT_EQ(mx, 254);
  EXPECT_EQ(std::accumulate(d.frames.back().begin(), d.frames.back().end(), 0L), 59097);
  EXPECT_EQ(d.frames.back()[5 + 11 * (5 + 11 * 8)], 175);
  const auto rows = read_smoke3d_sizes(fds_file("box_tiny", "box_tiny_1_1.s3d.sz"));
  ASSERT_EQ(rows.size(), 11u);
  double max_density = 0;
  for (const auto& r : rows) max_density = std::max(max_density, r.max_density);
  EXPECT_TRUE(matches_readme(max_density, "1.787175e-04"));
  const Smoke3dDensity rho =
      read_smoke3d_density(fds_file("box_tiny", "box_tiny_1_1.s3dd"), fds_file("box_tiny", "box_tiny_1_1.s3d.sz"));
  EXPECT_DOUBLE_EQ(rho.frames.back()[5 + 11 * (5 + 11 * 8)], 175.0 / 254.0 * rows.back().max_density);
}

TEST(FdsSmoke3d, HrrpuvAndTemperatureBytes) {
  const std::pair<const char*, std::pair<int, const char*>> cases[] = {{"box_tiny_1_2.s3d", {175, "827.758"}},
                                                                       {"box_tiny_1_3.s3d", {110, "883.452"}}};
  for (const auto& [file, expected] : cases) {
    const Smoke3dFile s = read_smoke3d_file(fds_file("box_tiny", file));
    int mx = 0;
    for (const auto& f : s.frames) mx = std::max(mx, int(*std::max_element(f.begin(), f.end())));
    EXPECT_EQ(mx, expected.first) << file;
    double maxval = 0;
    for (const auto& r : read_smoke3d_sizes(fds_file("box_tiny", std::string(file) + ".sz")))
      maxval = std::max(maxval, r.maxval);
    EXPECT_TRUE(matches_readme(maxval, expected.second)) << file;
  }
}

TEST(FdsSmoke3d, CorridorBytesAndLastSizeRow) {
  auto max_byte = [](const Smoke3dFile& s) {
    int mx = 0;
    for (const auto& f : s.frames) mx = std::max(mx, int(*std::max_element(f.begin(), f.end())));
    return mx;
  };
  const Smoke3dFile s = read_smoke3d_file(fds_file("corridor_100kw", "corridor_100kw_1_1.s3d"));
  EXPECT_EQ(s.times.size(), 31u);
  EXPECT_EQ(max_byte(s), 20);
  EXPECT_EQ(max_byte(read_smoke3d_file(fds_file("corridor_100kw", "corridor_100kw_1_1.s3dd"))), 254);
  EXPECT_EQ(max_byte(read_smoke3d_file(fds_file("corridor_100kw", "corridor_100kw_1_2.s3d"))), 254);
  EXPECT_EQ(max_byte(read_smoke3d_file(fds_file("corridor_100kw", "corridor_100kw_1_3.s3d"))), 183);
  double tmax = 0;
  for (const auto& r : read_smoke3d_sizes(fds_file("corridor_100kw", "corridor_100kw_1_3.s3d.sz")))
    tmax = std::max(tmax, r.maxval);
  EXPECT_TRUE(matches_readme(tmax, "1450.74"));
  const auto rows = read_smoke3d_sizes(fds_file("corridor_100kw", "corridor_100kw_1_1.s3d.sz"));
  ASSERT_EQ(rows.size(), 31u);
  const auto& r = rows.back();
  EXPECT_TRUE(matches_readme(r.time, "60.0"));
  EXPECT_EQ(r.nchars_in, 16575);
  EXPECT_EQ(r.nchars_out, 5189);
  EXPECT_TRUE(matches_readme(r.maxval, "16.49186"));
  EXPECT_EQ(r.nchars_density_out, 12484);
  EXPECT_TRUE(matches_readme(r.max_density, "7.716363e-05"));
}

TEST(FdsPlot3d, BoxTinyRangesAndSliceAgreement) {
  const Plot3dSolution q = read_plot3d_solution(fds_file("box_tiny", "box_tiny_1_5p00.q"));
  EXPECT_EQ(q.nodes, (std::array<int, 3>{11, 11, 11}));
  const char* lo[] = {"6.272977e-15", "0", "0", "20", "-0.8248305"};
  const char* hi[] = {"1.195253", "1.299985", "30", "161.6132", "1.840338"};
  for (int n = 0; n < 5; ++n) {
    const Range r = range_one(q.q[n]);
    EXPECT_TRUE(matches_readme(r.lo, lo[n])) << "quantity " << n;
    EXPECT_TRUE(matches_readme(r.hi, hi[n])) << "quantity " << n;
  }
  const std::size_t node_558 = 5 + 11 * (5 + 11 * 8);
  EXPECT_TRUE(matches_readme(q.q[0][node_558], "1.027875e-04"));
  const SliceFile s = read_slice_file(fds_file("box_tiny", "box_tiny_1_1.sf"));
  EXPECT_EQ(s.at(10, 5, 5, 8), q.q[0][node_558]);  // node-based slice = PLOT3D node average
}

TEST(FdsPlot3d, GridIblank) {
  const Plot3dGrid g = read_plot3d_grid(fds_file("box_tiny", "box_tiny_1.xyz"));
  EXPECT_EQ(g.nodes, (std::array<int, 3>{11, 11, 11}));
  std::vector<std::size_t> blanked;
  for (std::size_t n = 0; n < g.num_nodes(); ++n)
    if (g.iblank[n] == 0) blanked.push_back(n);
  EXPECT_EQ(blanked, (std::vector<std::size_t>{2 + 11 * 2, 2 + 11 * (2 + 11 * 1)}));
  EXPECT_FLOAT_EQ(g.x[10], 1.0f);
  const Plot3dGrid c = read_plot3d_grid(fds_file("corridor_100kw", "corridor_100kw_1.xyz"));
  EXPECT_EQ(c.nodes, (std::array<int, 3>{51, 13, 25}));
  EXPECT_EQ(std::count(c.iblank.begin(), c.iblank.end(), 0), 169);
}

TEST(FdsPlot3d, CorridorLastFileRanges) {
  const Plot3dSolution q = read_plot3d_solution(fds_file("corridor_100kw", "corridor_100kw_1_60p00.q"));
  const char* lo[] = {"1.339905e-17", "0", "0", "20", "-2.835242"};
  const char* hi[] = {"1.195253", "0.6713236", "30", "655.3462", "2.315865"};
  for (int n = 0; n < 5; ++n) {
    const Range r = range_one(q.q[n]);
    EXPECT_TRUE(matches_readme(r.lo, lo[n])) << "quantity " << n;
    EXPECT_TRUE(matches_readme(r.hi, hi[n])) << "quantity " << n;
  }
}

TEST(FdsBoundary, RadiationCaseWallFluxes) {
  const BoundaryFile b = read_boundary_file(fds_file("corridor_100kw_rad", "corridor_100kw_rad_1_2.bf"));
  EXPECT_EQ(b.label, "INCIDENT HEAT FLUX");
  EXPECT_EQ(b.units, "kW/m2");
  ASSERT_EQ(b.patches.size(), 33u);
  EXPECT_EQ(b.patches[0].ijk, (std::array<int, 6>{50, 50, 0, 2, 0, 24}));
  EXPECT_EQ(b.patches[0].ior, -1);
  EXPECT_EQ(b.patches[0].obst_index, 0);
  EXPECT_EQ(b.patches[0].mesh, 1);
  ASSERT_EQ(b.times.size(), 4u);
  Range r;
  for (const auto& patch : b.frames[3])
    for (float v : patch) {
      r.lo = std::min(r.lo, double(v));
      r.hi = std::max(r.hi, double(v));
    }
  EXPECT_TRUE(matches_readme(r.lo, "0"));
  EXPECT_TRUE(matches_readme(r.hi, "45.69"));
  for (const char* f : {"corridor_100kw_rad_1_1.bf", "corridor_100kw_rad_1_3.bf"}) {
    const BoundaryFile o = read_boundary_file(fds_file("corridor_100kw_rad", f));
    EXPECT_EQ(o.patches.size(), 33u);
    EXPECT_EQ(o.times.size(), 4u);
  }
  EXPECT_EQ(read_boundary_file(fds_file("corridor_100kw_rad", "corridor_100kw_rad_1_1.bf")).label, "WALL TEMPERATURE");
}

TEST(FdsBoundary, CellCentredIsNotImplemented) {
  const Error e =
      test::expect_error([] { read_boundary_file(fds_file("corridor_100kw_rad", "corridor_100kw_rad_1_2.bf"), true); });
  EXPECT_EQ(e.category(), ErrorCategory::NotImplemented);
}

}  // namespace
}  // namespace vst::mesh::fds
