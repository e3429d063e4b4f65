// --view and its options (app/views.h): the cameras they add to a case, the defaults they
// take from its first camera, the names they get, and an input error naming the option for
// every malformed string.
#include "app/views.h"

#include <gtest/gtest.h>

using namespace vst;
using vst::app::add_command_line_views;
using vst::app::ViewOptions;

namespace {
Case with_camera() {
  Case c;
  Camera first;
  first.name = "view1";
  first.fov = 75;
  first.resolution = {320, 200};
  first.samples_per_pixel = 9;
  first.exposure = -1;
  c.cameras.push_back(first);
  return c;
}

void expect_usage_error(Case c, const ViewOptions& v, const std::string& option, const std::string& needle) {
  const std::size_t before = c.cameras.size();
  try {
    add_command_line_views(c, v);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::Usage);
    EXPECT_EQ(exit_code(e.category()), 1);
    EXPECT_EQ(e.where().key, option) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  EXPECT_EQ(c.cameras.size(), before);
}
}  // namespace

TEST(Views, EyeAndTargetWithTheFirstCamerasSettings) {
  Case c = with_camera();
  ViewOptions v;
  v.views = {"1,2,1.6:4.5, 2, 1.5"};
  const auto names = add_command_line_views(c, v);
  ASSERT_EQ(names.size(), 1u);
  ASSERT_EQ(c.cameras.size(), 2u);
  const Camera& k = c.cameras[1];
  EXPECT_EQ(names[0], k.name);
  EXPECT_EQ(k.name, "view2");  // view1 is the case's
  EXPECT_EQ(k.position, glm::dvec3(1, 2, 1.6));
  EXPECT_EQ(k.look_at, glm::dvec3(4.5, 2, 1.5));
  EXPECT_EQ(k.type, Camera::Type::Pinhole);
  EXPECT_EQ(k.fov, 75);
  EXPECT_EQ(k.resolution, (std::array<int, 2>{320, 200}));
  EXPECT_EQ(k.samples_per_pixel, 9);
  EXPECT_EQ(k.exposure, -1);
  EXPECT_EQ(k.where.key, "--view");
}

TEST(Views, DefaultsWithoutCamerasAndTheOptionsOverrideThem) {
  Case c;
  ViewOptions v;
  v.views = {"0,0,1:1,0,1", "0,1,1:1,1,1", "0,2,1:1,2,1"};
  const std::vector<std::string> taken = {"view1", "view3"};  // recorded in metrics.json
  EXPECT_EQ(add_command_line_views(c, v, {taken.begin(), taken.end()}),
            (std::vector<std::string>{"view2", "view4", "view5"}));
  EXPECT_EQ(c.cameras[0].fov, 60);
  EXPECT_EQ(c.cameras[0].resolution, (std::array<int, 2>{1280, 720}));
  Case d = with_camera();
  v.views = {"0,0,1:1,0,1", "0,1,1:1,1,1"};
  v.names = {"door"};
  v.fov = 40;
  v.resolution = "64x48";
  EXPECT_EQ(add_command_line_views(d, v), (std::vector<std::string>{"door", "view2"}));
  EXPECT_EQ(d.cameras[1].fov, 40);
  EXPECT_EQ(d.cameras[2].resolution, (std::array<int, 2>{64, 48}));
  // An explicit name may be one metrics.json records: that view is rendered again.
  Case e;
  v.names = {"view1"};
  v.views = {"0,0,1:1,0,1"};
  EXPECT_EQ(add_command_line_views(e, v, {"view1"}), (std::vector<std::string>{"view1"}));
}

TEST(Views, MalformedOptionsAreInputErrorsNamingTheOption) {
  for (const char* bad : {"1,2,3", "1,2:3,4,5", "1,2,3:4,5,6:7,8,9", "1,2,x:3,4,5", "1,2,3:4,5,", "1,2,3:4,5,6,7",
                          "1,2,nan:3,4,5", ",,:,,", ""}) {
    ViewOptions v;
    v.views = {bad};
    expect_usage_error(Case{}, v, "--view", "x,y,z:x,y,z");
  }
  ViewOptions same;
  same.views = {"1,1,1:1,1,1"};
  expect_usage_error(Case{}, same, "--view", "differ");
  ViewOptions up;
  up.views = {"1,1,1:1,1,3"};  // straight up, along the default up
  expect_usage_error(Case{}, up, "--view", "'up'");
  for (const char* bad : {"640", "640x", "x480", "640x0", "640x480x2", "20000x10", "64.5x48", "-4x3"}) {
    ViewOptions v;
    v.views = {"0,0,1:1,0,1"};
    v.resolution = bad;
    expect_usage_error(Case{}, v, "--resolution", "WxH");
  }
  ViewOptions fov;
  fov.views = {"0,0,1:1,0,1"};
  fov.fov = 200;
  expect_usage_error(Case{}, fov, "--fov", "[1, 170]");
  ViewOptions taken;
  taken.views = {"0,0,1:1,0,1"};
  taken.names = {"view1"};
  expect_usage_error(with_camera(), taken, "--view-name", "camera named 'view1' exists already");
  ViewOptions twice;
  twice.views = {"0,0,1:1,0,1", "0,1,1:1,1,1"};
  twice.names = {"a", "a"};
  expect_usage_error(Case{}, twice, "--view-name", "'a'");
  ViewOptions extra;
  extra.views = {"0,0,1:1,0,1"};
  extra.names = {"a", "b"};
  expect_usage_error(Case{}, extra, "--view-name", "2 names");
  // Options for --view cameras without a --view would do nothing: refused.
  ViewOptions lone;
  lone.fov = 50;
  expect_usage_error(Case{}, lone, "--fov", "no --view");
  lone = {};
  lone.resolution = "10x10";
  expect_usage_error(Case{}, lone, "--resolution", "no --view");
  lone = {};
  lone.names = {"a"};
  expect_usage_error(Case{}, lone, "--view-name", "none is given");
}
