// The discriminator's replay of earlier rollouts: which steps it keeps, with
// what successor, a uniform sample of all of them, and through a state.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <stdexcept>
#include <string>

#include "hairl/il/discriminator_replay.h"
#include "hairl/rl/rollout.h"

namespace hairl {
namespace {

// `steps` steps of `envs` environments whose observations are all `mark`
// plus the row's number, so that where a kept sample came from reads off it.
Rollout numbered_rollout(int steps, int envs, double mark) {
  const int64_t rows = static_cast<int64_t>(steps) * envs;
  Rollout r;
  r.steps = steps;
  r.envs = envs;
  r.raw_observations = (torch::arange(rows, torch::kFloat) + mark)
                           .unsqueeze(1)
                           .expand({rows, 3})
                           .contiguous();
  r.prev_options = torch::arange(rows, torch::kLong) % 3;
  r.options = (torch::arange(rows, torch::kLong) + 1) % 2;
  r.actions = r.raw_observations.narrow(1, 0, 2) * 2;
  r.terminated = torch::zeros({rows}, torch::kBool);
  r.truncated = torch::zeros({rows}, torch::kBool);
  return r;
}

// A step is kept with its raw successor, the row B on, as long as the
// rollout holds it raw: not after the last step, not where the time limit
// cut the episode (its final state is normalised only).
TEST(DiscriminatorReplay, KeepsTheStepsWhoseSuccessorItHolds) {
  Rollout r = numbered_rollout(5, 2, 0);  // rows 0-9
  r.terminated[3] = true;
  r.truncated[4] = true;
  DiscriminatorReplay replay(100, 3, 2);
  at::Generator generator = at::detail::createCPUGenerator(1);
  replay.offer(r, r.actions, generator);
  EXPECT_EQ(replay.offered(), 7);  // rows 0-7 but the truncated 4
  ASSERT_EQ(replay.size(), 7);
  const ReplaySamples kept = replay.draw(100, generator);
  ASSERT_EQ(kept.rows(), 7);
  std::set<int> rows;
  for (int64_t k = 0; k < kept.rows(); ++k) {
    const int row = static_cast<int>(kept.raw_observations[k][0].item<float>());
    rows.insert(row);
    EXPECT_EQ(kept.raw_successors[k][0].item<float>(), row + 2) << row;
    EXPECT_EQ(kept.ended[k].item<bool>(), row == 3) << row;
    EXPECT_EQ(kept.prev_options[k].item<int64_t>(), row % 3) << row;
    EXPECT_EQ(kept.options[k].item<int64_t>(), (row + 1) % 2) << row;
    EXPECT_EQ(kept.actions[k][1].item<float>(), 2.0f * row) << row;
  }
  EXPECT_EQ(rows, (std::set<int>{0, 1, 2, 3, 5, 6, 7}));
  EXPECT_EQ(replay.draw(3, generator).rows(), 3);
}

// Full, it stays a uniform sample of every step offered: the first of 20
// rollouts keeps its twentieth of the samples, where a queue of the newest
// would keep none of it and a replay that stopped taking samples all of it.
// Over 200 seeds the mean share sits within 0.01 of 1/20 (its standard
// error at this size: 0.002).
TEST(DiscriminatorReplay, StaysAUniformSampleOfEveryStepOffered) {
  double share = 0;
  const int trials = 200, rollouts = 20;
  for (int seed = 0; seed < trials; ++seed) {
    DiscriminatorReplay replay(50, 3, 2);
    at::Generator generator = at::detail::createCPUGenerator(seed);
    for (int k = 0; k < rollouts; ++k) {
      const Rollout r = numbered_rollout(11, 1, 1000.0 * k);
      replay.offer(r, r.actions, generator);
    }
    ASSERT_EQ(replay.size(), 50);
    ASSERT_EQ(replay.offered(), 10 * rollouts);
    const ReplaySamples all = replay.draw(50, generator);
    share += (all.raw_observations.select(1, 0) < 1000)
                 .to(torch::kDouble)
                 .mean()
                 .item<double>() /
             trials;
  }
  EXPECT_NEAR(share, 1.0 / rollouts, 0.01);
}

// Through a run's state the replay comes back whole; a replay of other
// sizes is refused by name.
TEST(DiscriminatorReplay, ComesBackThroughAStateAndRefusesOtherSizes) {
  DiscriminatorReplay replay(20, 3, 2);
  at::Generator generator = at::detail::createCPUGenerator(3);
  for (int k = 0; k < 4; ++k) {
    const Rollout r = numbered_rollout(6, 2, 100.0 * k);
    replay.offer(r, r.actions, generator);
  }
  std::stringstream stream;
  {
    torch::serialize::OutputArchive archive;
    replay.save(archive);
    archive.save_to(stream);
  }
  DiscriminatorReplay loaded(20, 3, 2);
  {
    torch::serialize::InputArchive archive;
    archive.load_from(stream);
    loaded.load(archive);
  }
  EXPECT_EQ(loaded.offered(), replay.offered());
  ASSERT_EQ(loaded.size(), replay.size());
  at::Generator a = at::detail::createCPUGenerator(9),
                b = at::detail::createCPUGenerator(9);
  const ReplaySamples x = replay.draw(20, a), y = loaded.draw(20, b);
  EXPECT_TRUE(x.raw_observations.equal(y.raw_observations));
  EXPECT_TRUE(x.raw_successors.equal(y.raw_successors));
  EXPECT_TRUE(x.ended.equal(y.ended));
  EXPECT_TRUE(x.options.equal(y.options));
  EXPECT_TRUE(x.actions.equal(y.actions));

  stream.seekg(0);
  DiscriminatorReplay other(20, 5, 2);
  torch::serialize::InputArchive archive;
  archive.load_from(stream);
  try {
    other.load(archive);
    FAIL() << "a replay of 3-dimensional observations loaded into a 5's";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("raw_observations"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(DiscriminatorReplay(0, 3, 2), std::invalid_argument);
}

}  // namespace
}  // namespace hairl
