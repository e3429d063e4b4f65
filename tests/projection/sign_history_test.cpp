// The verdict history: one CSV row per sign, camera and frame carrying the verdict's values, and
// an SVG with one panel per sign and camera that marks each frame legible / visible / not.
#include "projection/sign_history.h"

#include <gtest/gtest.h>

#include <sstream>

namespace vst::projection {
namespace {

std::vector<SignHistoryRow> rows() {
  std::vector<SignHistoryRow> r;
  for (int f = 0; f < 4; ++f)
    for (const char* cam : {"a", "b"}) {
      SignHistoryRow row;
      row.sign = "EXIT";
      row.camera = cam;
      row.frame = f;
      row.time = 10.0 * f;
      row.verdict.contrast = 10.0 / (1 + 10 * f);
      row.verdict.visible = f < 3;
      row.verdict.legible = f < 2;
      row.verdict.jin.distance = 4.5;
      row.verdict.jin.s = 20.0 / (1 + f);
      row.verdict.jin.s_fds = 30.0 / (1 + f);
      r.push_back(row);
    }
  return r;
}

TEST(SignHistory, CsvHasOneRowPerSignCameraAndFrame) {
  const std::string csv = sign_history_csv(rows());
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_NE(header.find("fds_visibility_m"), std::string::npos);
  int n = 0, legible = 0;
  while (std::getline(in, line)) {
    ++n;
    // sign,camera,frame,time,visible,legible,...
    std::istringstream f(line);
    std::string cell[6];
    for (auto& c : cell) std::getline(f, c, ',');
    legible += cell[5] == "1";
  }
  EXPECT_EQ(n, 8);
  EXPECT_EQ(legible, 4);
}

TEST(SignHistory, SvgHasAPanelPerSignAndCameraAndAMarkPerFrame) {
  const std::string svg = sign_history_svg(rows(), SignCriteria{});
  std::size_t panels = 0, marks = 0;
  for (std::size_t p = svg.find("seen from"); p != std::string::npos; p = svg.find("seen from", p + 1)) ++panels;
  for (std::size_t p = svg.find("<circle"); p != std::string::npos; p = svg.find("<circle", p + 1)) ++marks;
  EXPECT_EQ(panels, 2u);
  EXPECT_EQ(marks, 8u);
  EXPECT_NE(svg.find("fill=\"green\""), std::string::npos);
  EXPECT_NE(svg.find("fill=\"red\""), std::string::npos);
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 7);
}

}  // namespace
}  // namespace vst::projection
