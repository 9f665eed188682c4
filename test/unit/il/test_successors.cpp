// The shaped f's successors: each step's S_{t+1}, and where h(S_{t+1}) is 0.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <stdexcept>

#include "hairl/il/successors.h"
#include "hairl/rl/rollout.h"
#include "hairl/rl/segments.h"

namespace hairl {
namespace {

// Row r's values all r: which row a successor came from reads off it.
torch::Tensor numbered_rows(int64_t rows, int64_t size, double offset = 0) {
  return (torch::arange(rows, torch::kFloat) + offset)
      .unsqueeze(1)
      .expand({rows, size})
      .contiguous();
}

// Time-major rows t * B + b: the row B on, S_T after the last step, S_final
// where the time limit cut the episode; only a termination ends it.
TEST(Successors, ARolloutsAreTheNextStepOfTheSameEnvironment) {
  const int steps = 3, envs = 2, size = 4, rows = steps * envs;
  Rollout r;
  r.steps = steps;
  r.envs = envs;
  r.observations = numbered_rows(rows, size);
  r.last_observations = numbered_rows(envs, size, 100);  // S_T: 100, 101
  r.terminated = torch::zeros({rows}, torch::kBool);
  r.truncated = torch::zeros({rows}, torch::kBool);
  r.truncation_observations = torch::zeros({rows, size});
  r.terminated[1] = true;  // env 1 at step 0
  r.truncated[2] = true;   // env 0 at step 1, its final state 50
  r.truncation_observations[2] = torch::full({size}, 50.0);
  const Successors next = rollout_successors(r);
  const std::vector<float> expected = {2, 3, 50, 5, 100, 101};
  ASSERT_EQ(next.observations.sizes(), r.observations.sizes());
  for (int row = 0; row < rows; ++row) {
    SCOPED_TRACE(row);
    EXPECT_TRUE(next.observations[row].equal(
        torch::full({size}, expected[static_cast<size_t>(row)])));
    EXPECT_EQ(next.ended[row].item<bool>(), row == 1);
  }
  // The raw ones take the same rows of the raw tensors.
  r.raw_observations = r.observations * -10;
  r.raw_last_observations = r.last_observations * -10;
  r.raw_truncation_observations = r.truncation_observations * -10;
  const Successors raw = raw_rollout_successors(r);
  EXPECT_TRUE(raw.observations.equal(next.observations * -10));
  EXPECT_TRUE(raw.ended.equal(next.ended));
  // select keeps rows together, and none stays none.
  const Successors picked = next.select(torch::tensor({4, 1}, torch::kLong));
  EXPECT_TRUE(picked.observations[0].equal(torch::full({size}, 100.0f)));
  EXPECT_TRUE(picked.ended.equal(torch::tensor({false, true})));
  EXPECT_FALSE(Successors{}.select(torch::tensor({0})).observations.defined());
}

// Episodes back to back: the next row within an episode; a terminated
// episode's last row ends it, a truncated one's stands in for its own
// successor (the next state was not recorded).
TEST(Successors, ADemosAreTheNextRowOfTheSameEpisode) {
  const int size = 3;
  const torch::Tensor rows = numbered_rows(5, size);
  Segments episodes;
  episodes.starts = {0, 3};
  episodes.lengths = {3, 2};
  const Successors next = demo_successors(rows, episodes, {true, false});
  const std::vector<float> expected = {1, 2, 0, 4, 4};
  for (int row = 0; row < 5; ++row) {
    SCOPED_TRACE(row);
    if (row != 2) {  // an ended row's successor is never scored
      EXPECT_TRUE(next.observations[row].equal(
          torch::full({size}, expected[static_cast<size_t>(row)])));
    }
    EXPECT_EQ(next.ended[row].item<bool>(), row == 2);
  }
  EXPECT_THROW(demo_successors(rows, episodes, {true}), std::logic_error);
}

}  // namespace
}  // namespace hairl
