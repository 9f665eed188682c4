// Offscreen frames and videos: not blank, different for different states,
// the option's colour where the robot is, an MP4 ffprobe reads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "../../command.h"
#include "../test_helpers.h"
#include "hairl/core/option_colours.h"
#include "hairl/sim/env.h"
#include "hairl/viz/offscreen_renderer.h"
#include "hairl/viz/video_writer.h"

namespace hairl {
namespace {

// Pixels whose colour is the option's hue, shaded: the channel the option's
// colour leads with is ahead of the others.
int pixels_like(const std::vector<uint8_t>& rgb, const Colour& c) {
  int n = 0;
  for (size_t p = 0; p + 2 < rgb.size(); p += 3) {
    const int r = rgb[p], g = rgb[p + 1], b = rgb[p + 2];
    const bool blue = c.b > c.r && c.b > c.g;
    if (blue ? (b > r + 40 && b > g + 15) : (r > g + 40 && r > b + 40)) ++n;
  }
  return n;
}

double spread(const std::vector<uint8_t>& rgb) {
  double sum = 0, sq = 0;
  for (uint8_t v : rgb) {
    sum += v;
    sq += double(v) * v;
  }
  const double mean = sum / rgb.size();
  return std::sqrt(sq / rgb.size() - mean * mean);
}

struct RenderTest : ::testing::Test {
  test::TaskFixture f = test::load_task("hopper");
  Env env{f.model, f.task, 0};
  void SetUp() override { env.reset(0); }
};

TEST_F(RenderTest, AFrameShowsTheRobotInItsOptionsColour) {
  OffscreenRenderer renderer(env.model(), {320, 240, "track"});
  const std::vector<uint8_t> plain = renderer.render(env.data(), {-1, ""});
  ASSERT_EQ(plain.size(), 3u * 320 * 240);
  EXPECT_GT(spread(plain), 20.0);  // not a blank frame
  // Option 0 is blue; the Hopper's own colour is not.
  const Colour blue = option_colour(0);
  EXPECT_LT(pixels_like(plain, blue), 20);
  const std::vector<uint8_t> coloured = renderer.render(env.data(), {0, ""});
  const int robot = pixels_like(coloured, blue);
  EXPECT_GT(robot, 150);
  // The tracking camera keeps the robot in the middle third across.
  std::vector<uint8_t> middle;
  for (int y = 0; y < 240; ++y) {
    middle.insert(middle.end(), coloured.begin() + 3 * (y * 320 + 107),
                  coloured.begin() + 3 * (y * 320 + 213));
  }
  EXPECT_GT(pixels_like(middle, blue), 0.9 * robot);
}

TEST_F(RenderTest, DifferentStatesGiveDifferentFrames) {
  OffscreenRenderer renderer(env.model(), {160, 120, "track"});
  const std::vector<uint8_t> first = renderer.render(env.data(), {-1, ""});
  Eigen::VectorXd action = Eigen::VectorXd::Constant(env.action_size(), 1.0);
  for (int i = 0; i < 30 && !env.episode_done(); ++i) env.step(action);
  const std::vector<uint8_t> later = renderer.render(env.data(), {-1, ""});
  int differ = 0;
  for (size_t i = 0; i < first.size(); ++i) differ += first[i] != later[i];
  EXPECT_GT(differ, 300);
}

TEST_F(RenderTest, BadSettingsAreRefusedByName) {
  try {
    OffscreenRenderer renderer(env.model(), {160, 120, "nowhere"});
    FAIL() << "an unknown camera was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("camera 'nowhere'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(OffscreenRenderer(env.model(), {8, 120, "track"}),
               std::runtime_error);
}

TEST_F(RenderTest, AnMp4HasTheFramesAndSizeAsked) {
  const std::string mp4 = ::testing::TempDir() + "hairl_render_" +
                          std::to_string(::getpid()) + ".mp4";
  OffscreenRenderer renderer(env.model(), {160, 120, "track"});
  VideoWriter video(mp4, 160, 120, 25.0);
  Eigen::VectorXd action = Eigen::VectorXd::Constant(env.action_size(), 0.5);
  for (int i = 0; i < 12; ++i) {
    video.add(renderer.render(env.data(), {i % 2, "step"}));
    if (!env.episode_done()) env.step(action);
  }
  video.close();
  const auto probe = test::run_command(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=width,height,nb_read_frames -of csv=p=0 " +
      mp4);
  EXPECT_EQ(probe.output, "160,120,12\n");
  std::remove(mp4.c_str());
}

}  // namespace
}  // namespace hairl
