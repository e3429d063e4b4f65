// Plots of the validation reports (validation/plot.h): pixel invariants of the rendered image,
// independent of the layout's exact numbers. Markers are found as connected blobs of a series'
// colour; lines must join them; nothing of a series lies outside the frame.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "validation/plot.h"

namespace vst::validation::plot {
namespace {
namespace fs = std::filesystem;
using Rgb = std::array<std::uint8_t, 3>;

struct Blob {
  double cx = 0, cy = 0;
  int pixels = 0;
};

// 8-connected blobs of colour c, in scan order of their first pixel.
std::vector<Blob> blobs(const projection::Raster& r, Rgb c) {
  std::vector<char> seen(std::size_t(r.width) * std::size_t(r.height), 0);
  std::vector<Blob> out;
  for (int y0 = 0; y0 < r.height; ++y0)
    for (int x0 = 0; x0 < r.width; ++x0) {
      if (seen[std::size_t(y0) * std::size_t(r.width) + std::size_t(x0)] || r.get(x0, y0) != c) continue;
      Blob b;
      std::vector<std::array<int, 2>> stack{{x0, y0}};
      seen[std::size_t(y0) * std::size_t(r.width) + std::size_t(x0)] = 1;
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        b.cx += x, b.cy += y, ++b.pixels;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u < 0 || v < 0 || u >= r.width || v >= r.height) continue;
            char& s = seen[std::size_t(v) * std::size_t(r.width) + std::size_t(u)];
            if (!s && r.get(u, v) == c) s = 1, stack.push_back({u, v});
          }
      }
      b.cx /= b.pixels, b.cy /= b.pixels;
      out.push_back(b);
    }
  return out;
}

// Blobs of colour c that are not inside the legend box.
std::vector<Blob> data_blobs(const Rendered& r, Rgb c) {
  std::vector<Blob> out;
  for (const Blob& b : blobs(r.image, c))
    if (!(b.cx >= r.legend_x0 && b.cx <= r.legend_x1 && b.cy >= r.legend_y0 && b.cy <= r.legend_y1)) out.push_back(b);
  return out;
}

int count_outside_frame(const Rendered& r, Rgb c) {
  int n = 0;
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x)
      if (r.image.get(x, y) == c && !(x > r.frame_x0 && x < r.frame_x1 && y > r.frame_y0 && y < r.frame_y1)) ++n;
  return n;
}

Series points(std::vector<double> x, std::vector<double> y, bool lines, bool markers, std::string label = "s") {
  Series s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.lines = lines;
  s.markers = markers;
  return s;
}

TEST(Plot, LineJoinsItsMarkersAndStaysInsideTheFrame) {
  const Axes axes{"line", "x", "y", false, false};
  // Diagonal bottom-left to top-right: the legend goes to an empty corner, off the line.
  const std::vector<double> x{0.0, 1.0, 2.0}, y{0.0, 5.0, 10.0};
  const Rendered m = render(axes, {points(x, y, false, true)});
  const std::vector<Blob> marks = data_blobs(m, series_colour(0));
  ASSERT_EQ(marks.size(), 3u);
  EXPECT_LT(marks[2].cx, marks[0].cx);  // scan order: the top-right point comes first
  const Rendered l = render(axes, {points(x, y, true, false)});
  // Every step along the segment between the first two data points has the colour within 1 px.
  const Blob a = marks[2], b = marks[1];
  int hits = 0, steps = 0;
  for (double t = 0.05; t <= 0.95; t += 0.01, ++steps) {
    const int px = int(std::lround(a.cx + t * (b.cx - a.cx))), py = int(std::lround(a.cy + t * (b.cy - a.cy)));
    bool near = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) near = near || l.image.get(px + dx, py + dy) == series_colour(0);
    hits += near;
  }
  EXPECT_EQ(hits, steps);
  // Away from the line (the other diagonal, off the centre where they cross, outside the
  // legend) there is none of it.
  int checked = 0;
  for (double t : {0.15, 0.2, 0.25, 0.3, 0.7, 0.75, 0.8, 0.85}) {
    const int px = int(std::lround(marks[0].cx + t * (marks[2].cx - marks[0].cx)));
    const int py = int(std::lround(marks[2].cy + t * (marks[0].cy - marks[2].cy)));
    if (px >= l.legend_x0 && px <= l.legend_x1 && py >= l.legend_y0 && py <= l.legend_y1) continue;
    EXPECT_NE(l.image.get(px, py), series_colour(0)) << px << " " << py;
    ++checked;
  }
  EXPECT_GE(checked, 4);
  EXPECT_EQ(count_outside_frame(m, series_colour(0)), 0);
  EXPECT_EQ(count_outside_frame(l, series_colour(0)), 0);
}

TEST(Plot, NothingOfASeriesOutsideTheFrameEvenForWideData) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<double> x{-1e6, 3, nan, 7, 1e6, 2}, y{1e-3, -4e5, 1, inf, 9e5, 0};
  const Rendered r = render({"", "", "", false, false}, {points(x, y, true, true), points(y, x, true, true)});
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(count_outside_frame(r, series_colour(k)), 0);
    EXPECT_GT(blobs(r.image, series_colour(k)).size(), 0u);
  }
  EXPECT_GT(r.frame_x0, 0);
  EXPECT_LT(r.frame_x1, r.image.width - 1);
  EXPECT_LT(r.frame_y1, r.image.height - 1);
}

TEST(Plot, LogAxisGivesEveryDecadeTheSameWidth) {
  const std::vector<double> x{10, 100, 1000}, y{1, 1, 1};
  const Rendered log = render({"", "", "", true, false}, {points(x, y, false, true)});
  const auto m = data_blobs(log, series_colour(0));
  ASSERT_EQ(m.size(), 3u);
  EXPECT_NEAR(m[1].cx - m[0].cx, m[2].cx - m[1].cx, 1.0);
  EXPECT_GT(m[1].cx - m[0].cx, 100.0);  // an 800 px plot over 2 decades
  // The same data on a linear axis: 10 and 100 almost coincide.
  const auto lin = data_blobs(render({"", "", "", false, false}, {points(x, y, false, true)}), series_colour(0));
  ASSERT_GE(lin.size(), 2u);
  EXPECT_GT(lin.back().cx - lin.front().cx, 5 * 60.0);
  // Log y: 10 and 100 (and 100 and 1000) a fixed distance apart vertically, 10 lowest.
  const auto v = data_blobs(render({"", "", "", false, true}, {points(y, x, false, true)}), series_colour(0));
  ASSERT_EQ(v.size(), 3u);  // scan order: 1000 (top) first
  EXPECT_NEAR(v[1].cy - v[0].cy, v[2].cy - v[1].cy, 1.0);
  EXPECT_GT(v[2].cy, v[0].cy);
}

TEST(Plot, PointsAtOrBelowZeroAreSkippedOnLogAxes) {
  const std::vector<double> x{1, 10, -5, 0, 100}, y{2, 3, 4, 5, 6};
  EXPECT_EQ(data_blobs(render({"", "", "", true, false}, {points(x, y, false, true)}), series_colour(0)).size(), 3u);
  EXPECT_EQ(data_blobs(render({"", "", "", false, false}, {points(x, y, false, true)}), series_colour(0)).size(), 5u);
  EXPECT_EQ(data_blobs(render({"", "", "", false, true}, {points(y, x, false, true)}), series_colour(0)).size(), 3u);
  // No usable point at all still renders the axes.
  const Rendered empty = render({"t", "x", "y", true, true}, {points({-1, 0}, {-1, 0}, true, true)});
  EXPECT_EQ(blobs(empty.image, series_colour(0)).size(), 1u);  // the legend's sample only
}

TEST(Plot, SeriesHaveDistinctColoursAndMarkerShapes) {
  std::vector<Series> s;
  for (int k = 0; k < 4; ++k) {
    std::string label = "s";  // (+= : GCC 12 gives a false -Wrestrict on "s" + to_string)
    label += std::to_string(k);
    s.push_back(points({1.0 + k, 2.0 + k}, {1.0, 2.0}, false, true, label));
  }
  const Rendered r = render({"", "", "", false, false}, s);
  std::vector<int> sizes;
  for (std::size_t k = 0; k < 4; ++k) {
    for (std::size_t j = 0; j < k; ++j) EXPECT_NE(series_colour(k), series_colour(j));
    const auto b = data_blobs(r, series_colour(k));
    ASSERT_EQ(b.size(), 2u) << k;
    EXPECT_EQ(b[0].pixels, b[1].pixels);  // the same shape at each point of a series
    sizes.push_back(b[0].pixels);
  }
  // Circle, square, triangle, diamond: different pixel counts.
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t j = 0; j < k; ++j) EXPECT_NE(sizes[k], sizes[j]);
}

TEST(Plot, LegendMakesRoomRatherThanHideAMarker) {
  // Markers in all four corners of the data: the legend must not cover any of them.
  std::vector<Series> s{points({0, 1, 0, 1}, {0, 0, 1, 1}, false, true, "a rather long legend label for corners")};
  for (bool log : {false, true}) {
    const Rendered r = render({"", "", "", false, log},
                              log ? std::vector<Series>{points({0, 1, 0, 1}, {1, 1, 10, 10}, false, true, "x")} : s);
    const auto all = blobs(r.image, series_colour(0));
    int outside_legend = 0;
    for (const Blob& b : all)
      outside_legend +=
          !(b.cx >= r.legend_x0 - 8 && b.cx <= r.legend_x1 + 8 && b.cy >= r.legend_y0 - 8 && b.cy <= r.legend_y1 + 8);
    EXPECT_EQ(outside_legend, 4) << "log " << log;
  }
}

TEST(Plot, TicksAndLabels) {
  const Ticks lin = make_ticks(0.013, 0.87, false);
  EXPECT_DOUBLE_EQ(lin.lo, 0.0);
  EXPECT_NEAR(lin.hi, 1.0, 1e-12);
  ASSERT_EQ(lin.major.size(), 6u);  // 0, 0.2, ..., 1
  EXPECT_NEAR(lin.major[1], 0.2, 1e-12);
  const Ticks lg = make_ticks(3e-4, 150, true);
  EXPECT_NEAR(lg.lo, 1e-4, 1e-18);
  EXPECT_NEAR(lg.hi, 1e3, 1e-9);
  EXPECT_EQ(lg.major.size(), 8u);  // every decade 1e-4 .. 1e3
  EXPECT_EQ(lg.minor.size(), 7u * 8u);
  const Ticks narrow = make_ticks(12, 80, true);  // one decade: 1-2-5 labels
  EXPECT_EQ(narrow.major.size(), 4u);             // 10 20 50 100
  EXPECT_EQ(tick_label(1e-4, true, 0), "1e-4");
  EXPECT_EQ(tick_label(0.01, true, 0), "0.01");
  EXPECT_EQ(tick_label(2e5, true, 0), "2e5");
  EXPECT_EQ(tick_label(0.4, false, 0.2), "0.4");
  EXPECT_EQ(tick_label(1e-17, false, 0.2), "0");
  EXPECT_EQ(tick_label(250, false, 50), "250");
}

TEST(Plot, FontCoversPrintableAscii) {
  for (char c = 33; c < 127; ++c) {
    int ink = 0;
    for (auto row : glyph(c)) ink += row != 0;
    EXPECT_GT(ink, 0) << c;
  }
  EXPECT_NE(glyph('A'), glyph('B'));
  EXPECT_EQ(glyph('\x01'), glyph('?'));
}

TEST(Plot, BadLengthIsAnInternalError) {
  try {
    render({}, {points({1, 2, 3}, {1, 2}, true, true)});
    FAIL() << "no error";
  } catch (const Error& e) { EXPECT_EQ(e.category(), ErrorCategory::Internal); }
}

TEST(Plot, WritesAnRgbPngAndNamesTheFileOnFailure) {
  const fs::path dir = fs::temp_directory_path() / ("vst_plot_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "p.png";
  const std::vector<Series> s{points({1, 2, 3}, {3, 1, 2}, true, true, "a")};
  write_png(file, {"title", "x", "y", false, false}, s, 640, 480);
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.width, 640);
  EXPECT_EQ(spec.height, 480);
  EXPECT_EQ(spec.nchannels, 3);
  std::vector<std::uint8_t> pixels(std::size_t(640) * 480 * 3);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data()));
  in->close();
  EXPECT_EQ(pixels, render({"title", "x", "y", false, false}, s, 640, 480).image.rgb);
  // A file where the folder should be: Io, naming the plot.
  std::ofstream(dir / "blocker") << "x";
  try {
    write_png(dir / "blocker" / "q.png", {}, s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::Io);
    EXPECT_NE(std::string(e.what()).find("q.png"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vst::validation::plot
