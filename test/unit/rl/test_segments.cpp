// A rollout split into its episodes.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "hairl/rl/segments.h"

namespace hairl {
namespace {

TEST(Segments, SplitARolloutAtEpisodeStarts) {
  // 2 environments x 4 steps, time-major; option count 2 (dummy 2).
  // env 0 starts a new episode at t = 2; env 1 runs through.
  const torch::Tensor prev = torch::tensor({2, 1, 0, 1, 2, 0, 1, 1});
  const Segments s = rollout_segments(prev, 4, 2, 2);
  ASSERT_EQ(s.count(), 3);
  EXPECT_EQ(s.rows(), 8);
  EXPECT_EQ(s.row(0, 1), 2);  // env 0, t = 1
  EXPECT_EQ(s.lengths[0], 2);
  EXPECT_EQ(s.starts[1], 4);  // env 0's second episode starts at t = 2
  EXPECT_EQ(s.lengths[2], 4);
  const torch::Tensor options = torch::tensor({0, 1, 1, 1, 1, 1, 0, 0});
  const torch::Tensor p = previous_options(options, s, 2);
  EXPECT_TRUE(p.equal(torch::tensor({2, 2, 0, 1, 2, 1, 1, 1})));
}

}  // namespace
}  // namespace hairl
