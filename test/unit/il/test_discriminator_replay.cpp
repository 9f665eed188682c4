// The discriminator's replay of earlier rollouts: which steps it keeps, with
// what successor, a uniform sample of all of them, and through a state.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hairl/il/adversarial_reward.h"
#include "hairl/il/demo_batch.h"
#include "hairl/il/discriminator_replay.h"
#include "hairl/il/progress.h"
#include "hairl/rl/control_limits.h"
#include "hairl/rl/rollout.h"
#include "trainer_fixtures.h"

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
  r.log_prob_high = torch::zeros({rows});
  r.log_prob_low = torch::zeros({rows});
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
  EXPECT_EQ(replay.draw(10, generator).rows(), 0);
  replay.offer(r, -0.5 * r.actions, generator);  // "executed": told apart
  EXPECT_EQ(replay.offered(), 7);                // rows 0-7 but the truncated 4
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
    EXPECT_EQ(kept.executed[k][1].item<float>(), -1.0f * row) << row;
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
  EXPECT_TRUE(x.prev_options.equal(y.prev_options));
  EXPECT_TRUE(x.options.equal(y.options));
  EXPECT_TRUE(x.actions.equal(y.actions));
  EXPECT_TRUE(x.executed.equal(y.executed));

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
  // A state without a replay, and one whose count of steps offered does
  // not match what it holds.
  const auto refusal = [](torch::serialize::OutputArchive& saved) {
    std::stringstream bytes;
    saved.save_to(bytes);
    torch::serialize::InputArchive archive;
    archive.load_from(bytes);
    DiscriminatorReplay replay(20, 3, 2);
    try {
      replay.load(archive);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  torch::serialize::OutputArchive empty;
  empty.write("something", torch::zeros({1}));
  EXPECT_NE(refusal(empty).find("has no raw_observations"), std::string::npos)
      << refusal(empty);
  torch::serialize::OutputArchive miscounted;
  replay.save(miscounted);
  miscounted.write("replay_offered", torch::tensor({int64_t{5}}));
  EXPECT_NE(refusal(miscounted).find("holds 20 samples of 5 offered"),
            std::string::npos)
      << refusal(miscounted);
  EXPECT_THROW(DiscriminatorReplay(0, 3, 2), std::invalid_argument);
}

// What the replay is for. The discriminator trains once against a policy
// that stays at +3 (a hopper that stands), then four times against one at
// -3, the expert at 0. The first update leaves f(expert) - f(+3) the same
// with or without the replay (an empty replay draws nothing). Later,
// without the replay, the updates that never see +3 wear that gap down
// (measured, three seeds: from 3.3-3.7 to 2.0-2.6); with it, they widen it
// (to 7.1-7.7): the reward does not forget the earlier policy.
TEST(DiscriminatorReplay, KeepsTheDiscriminatorScoringAnEarlierPolicyLow) {
  const test::TaskFixture fixture = test::load_task("hopper");
  const ControlLimits limits(*fixture.model);
  const int64_t rows = 256;
  const auto at = [&](double offset) {
    Rollout r = numbered_rollout(static_cast<int>(rows), 1, 0);
    r.raw_observations = torch::randn({rows, 11}) * 0.3 + offset;
    r.observations = r.raw_observations;  // the normaliser starts at 0 +- 1
    r.actions = torch::randn({rows, 3}) * 0.3;
    r.prev_options = torch::zeros({rows}, torch::kLong);
    r.options = torch::zeros({rows}, torch::kLong);
    return r;
  };
  for (int seed = 0; seed < 3; ++seed) {
    SCOPED_TRACE(seed);
    double first[2], last[2];  // f(expert) - f(+3), without and with
    for (const int replay : {0, 1000}) {
      torch::manual_seed(seed);
      TrainerConfig config = test::tiny_config("hairl");
      config.airl_reward = AirlRewardForm::kF;
      config.discriminator_epochs = 20;
      config.discriminator_replay = replay;
      config.gradient_penalty = 0;
      const Policy policy = make_policy(11, 3, config.policy);
      const auto reward =
          AdversarialReward::make(Imitation::kAirl, config, policy, limits);
      DemoBatch demos;
      demos.observations = (torch::randn({rows, 11}) * 0.3).to(torch::kDouble);
      demos.actions = torch::randn({rows, 3}) * 0.3;
      demos.segments.starts = {0};
      demos.segments.lengths = {rows};
      demos.episode_terminated = {false};
      const torch::Tensor normalized = policy->normalize(demos.observations);
      const torch::Tensor labels = torch::zeros({rows}, torch::kLong);
      Rollout expert = at(0.0);
      expert.observations = normalized;
      const Rollout standing = at(3.0), falling = at(-3.0);
      const auto gap = [&] {
        return reward->rewards(expert).mean().item<double>() -
               reward->rewards(standing).mean().item<double>();
      };
      at::Generator generator = at::detail::createCPUGenerator(seed);
      TrainerProgress p;
      reward->train(standing, demos, normalized, labels, generator, p);
      first[replay > 0] = gap();
      for (int k = 0; k < 4; ++k) {
        reward->train(falling, demos, normalized, labels, generator, p);
      }
      last[replay > 0] = gap();
    }
    EXPECT_EQ(first[0], first[1]);
    EXPECT_GT(first[0], 0.0);
    EXPECT_LT(last[0], first[0]) << "without the replay the gap wears down";
    EXPECT_GT(last[1], 1.5 * first[1]) << "with it, it widens";
  }
}

}  // namespace
}  // namespace hairl
