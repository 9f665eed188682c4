// rostest probe of the viewer: RViz with config/hairl.rviz under Xvfb shows
// the deployed robot (pixels of its colour, not a blank or grey window), and
// it moves between two screenshots.
#include <gtest/gtest.h>
#include <ros/package.h>
#include <ros/ros.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../command.h"
#include "ros_test_helpers.h"

namespace {

constexpr int kWidth = 1024, kHeight = 768;

// Which pixels of a screenshot are the Hopper's (its model colour, 0.8, 0.6,
// 0.4, shaded): warm, where the grid, floor, background and panels are grey.
std::vector<bool> robot_pixels(const std::string& raw_rgb) {
  std::ifstream in(raw_rgb, std::ios::binary);
  const std::vector<unsigned char> rgb((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  std::vector<bool> robot;
  if (rgb.size() != static_cast<size_t>(3 * kWidth * kHeight)) return robot;
  robot.resize(kWidth * kHeight);
  for (size_t p = 0; p < robot.size(); ++p) {
    const int r = rgb[3 * p], g = rgb[3 * p + 1], b = rgb[3 * p + 2];
    robot[p] = r > 90 && r > g + 15 && g > b + 15;
  }
  return robot;
}

int count(const std::vector<bool>& mask) {
  int n = 0;
  for (bool m : mask) n += m;
  return n;
}

class Viewer : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "hairl_rviz_" + std::to_string(::getpid());
    hairl::test::run_command("mkdir -p " + dir_);
    // Xvfb picks a free display and writes its number.
    const auto started = hairl::test::run_command(
        "Xvfb -displayfd 3 -screen 0 " + std::to_string(kWidth) + "x" +
        std::to_string(kHeight) + "x24 3> " + dir_ +
        "/display > /dev/null 2> " + dir_ + "/xvfb.log & echo $! > " + dir_ +
        "/xvfb.pid; for i in $(seq 100); do [ -s " + dir_ +
        "/display ] && break; sleep 0.1; done; cat " + dir_ + "/display");
    display_ = ":" + started.output.substr(0, started.output.find('\n'));
    ASSERT_GT(display_.size(), 1u) << "Xvfb did not start";
    hairl::test::run_command(
        "DISPLAY=" + display_ + " rosrun rviz rviz -d " +
        ros::package::getPath("hairl") + "/config/hairl.rviz > " + dir_ +
        "/rviz.log 2>&1 & echo $! > " + dir_ + "/rviz.pid");
  }
  void TearDown() override {
    hairl::test::run_command("kill $(cat " + dir_ + "/rviz.pid) $(cat " + dir_ +
                             "/xvfb.pid) 2> /dev/null; sleep 1; rm -rf " +
                             dir_);
  }
  std::vector<bool> screenshot(const std::string& name) {
    const std::string raw = dir_ + "/" + name + ".raw";
    hairl::test::run_command(
        "ffmpeg -loglevel error -y -f x11grab -video_size " +
        std::to_string(kWidth) + "x" + std::to_string(kHeight) + " -i " +
        display_ + " -frames:v 1 -f rawvideo -pix_fmt rgb24 " + raw);
    return robot_pixels(raw);
  }
  std::string dir_, display_;
};

TEST_F(Viewer, RvizShowsTheDeployedRobotMoving) {
  // RViz takes a few seconds to come up and receive the markers.
  std::vector<bool> first;
  for (int attempt = 0; attempt < 60 && count(first) < 800; ++attempt) {
    ros::WallDuration(1.0).sleep();
    first = screenshot("first");
  }
  ASSERT_GE(count(first), 800)
      << "no robot in RViz's window; "
      << hairl::test::run_command("tail -n 20 " + dir_ + "/rviz.log").output;
  ros::WallDuration(0.5).sleep();
  const std::vector<bool> second = screenshot("second");
  ASSERT_GE(count(second), 800);
  int changed = 0;
  for (size_t p = 0; p < first.size(); ++p) changed += first[p] != second[p];
  EXPECT_GT(changed, 100) << "the robot did not move between screenshots";
}

}  // namespace

int main(int argc, char** argv) {
  return hairl::test::run_all_tests(argc, argv, "test_rviz");
}
