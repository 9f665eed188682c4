// GAE, reward scaling, rollouts and PPO learning a tiny task.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <sstream>

#include "../point_task.h"
#include "hairl/rl/collector.h"
#include "hairl/rl/evaluation.h"
#include "hairl/rl/gae.h"
#include "hairl/rl/ppo.h"
#include "hairl/rl/reward_scaler.h"
#include "rollout_fixtures.h"

namespace hairl {
namespace {

TEST(Gae, MatchesAHandComputationAndCutsAtEpisodeEnds) {
  // One environment, 4 steps, the episode ends after step 1.
  const torch::Tensor rewards = torch::tensor({1.0, 2.0, 3.0, 4.0});
  const torch::Tensor values = torch::tensor({0.5, 0.25, 1.0, 2.0});
  const torch::Tensor ends = torch::tensor({false, true, false, false});
  const torch::Tensor last = torch::tensor({10.0});
  const double g = 0.9, l = 0.8;
  const Advantages a = compute_gae(rewards, values, ends, last, 4, 1, g, l);
  const double d3 = 4.0 + g * 10.0 - 2.0;
  const double d2 = 3.0 + g * 2.0 - 1.0;
  const double d1 = 2.0 - 0.25;  // ended: no bootstrap
  const double d0 = 1.0 + g * 0.25 - 0.5;
  const double a3 = d3, a2 = d2 + g * l * a3, a1 = d1, a0 = d0 + g * l * a1;
  EXPECT_NEAR(a.advantages[0].item<double>(), a0, 1e-5);
  EXPECT_NEAR(a.advantages[1].item<double>(), a1, 1e-5);
  EXPECT_NEAR(a.advantages[2].item<double>(), a2, 1e-5);
  EXPECT_NEAR(a.advantages[3].item<double>(), a3, 1e-5);
  EXPECT_NEAR(a.returns[2].item<double>(), a2 + 1.0, 1e-5);
}

TEST(Gae, KeepsEnvironmentsApart) {
  // Two environments interleaved time-major: each sees only its own values.
  const torch::Tensor rewards = torch::tensor({1.0, 0.0, 1.0, 0.0});
  const torch::Tensor values = torch::zeros({4});
  const torch::Tensor ends = torch::zeros({4}, torch::kBool);
  const Advantages a = compute_gae(rewards, values, ends,
                                   torch::tensor({0.0, 5.0}), 2, 2, 1.0, 1.0);
  EXPECT_NEAR(a.advantages[0].item<double>(), 2.0, 1e-6);  // env 0: 1 + 1
  EXPECT_NEAR(a.advantages[1].item<double>(), 5.0, 1e-6);  // env 1: bootstrap 5
}

TEST(RewardScaler, DividesByTheDiscountedReturnsSpread) {
  RewardScaler scaler(1, 0.0);  // gamma 0: the returns are the rewards
  const torch::Tensor r = torch::tensor({2.0, -2.0, 2.0, -2.0});
  const torch::Tensor scaled =
      scaler.scale(r, torch::zeros({4}, torch::kBool), 4);
  EXPECT_NEAR(scaled[0].item<double>(), 1.0, 1e-4);  // std of +-2 is 2
  EXPECT_NEAR(scaled[1].item<double>(), -1.0, 1e-4);
}

// A small SA policy for the point task (2 observations, 1 action).
Policy small_point_policy(int options) {
  PolicyConfig config;
  config.options = options;
  config.embedding = 4;
  config.actor_hidden = {8};
  config.critic_hidden = {8};
  return make_policy(2, 1, config);
}

TEST(Collector, RecordsTruncationValuesAndEpisodeStarts) {
  auto f = test::point_reach();
  torch::manual_seed(0);
  Policy policy = small_point_policy(2);
  Collector collector(f.model, f.task, 3, 2, 1);
  const Rollout r = collector.collect(*policy, 60, true, true);
  ASSERT_EQ(r.observations.size(0), 180);
  // The horizon is 50: every environment is truncated once, at step 49.
  EXPECT_EQ(r.truncated.sum().item<int64_t>(), 3);
  EXPECT_EQ(r.terminated.sum().item<int64_t>(), 0);
  for (int b = 0; b < 3; ++b) {
    EXPECT_TRUE(r.truncated[49 * 3 + b].item<bool>());
    EXPECT_NE(r.truncation_value[49 * 3 + b].item<double>(), 0.0);
    // The cut episode's final state, its last step's successor: not the
    // next row, which starts the next episode.
    EXPECT_FALSE(r.truncation_observations[49 * 3 + b].equal(
        r.observations[50 * 3 + b]));
    // Steps 0 and 50 start episodes: previous option is the dummy N = 2.
    EXPECT_EQ(r.prev_options[b].item<int64_t>(), 2);
    EXPECT_EQ(r.prev_options[50 * 3 + b].item<int64_t>(), 2);
    EXPECT_EQ(r.prev_options[51 * 3 + b].item<int64_t>(),
              r.options[50 * 3 + b].item<int64_t>());
  }
  EXPECT_EQ(r.episode_lengths, (std::vector<int>{50, 50, 50}));
  // Other rows keep no final state.
  EXPECT_EQ(r.truncation_observations.ne(0).any(-1).sum().item<int64_t>(), 3);
}

// Each step's successor, which AIRL's shaped f needs: the next row, and
// after the last step S_T, the state the next rollout starts from (the
// normaliser held still), in every slice.
TEST(Collector, KeepsTheStateAfterTheLastStep) {
  auto f = test::point_reach();
  torch::manual_seed(0);
  Policy policy = small_point_policy(2);
  Collector collector(f.model, f.task, 3, 2, 1);
  const Rollout first = collector.collect(*policy, 7, false, true);
  const Rollout second = collector.collect(*policy, 7, false, true);
  ASSERT_EQ(first.last_observations.sizes(), torch::IntArrayRef({3, 2}));
  EXPECT_TRUE(
      first.last_observations.equal(second.observations.slice(0, 0, 3)));
  EXPECT_FALSE(first.last_observations.equal(
      first.observations.slice(0, first.observations.size(0) - 3)));
}

// argmax_option_envs: those environments take the argmax option (their rows
// marked not sampled), and PPO's high level learns from the other rows only,
// so a rollout of nothing but argmax options leaves it as it was.
TEST(Collector, ArgmaxOptionEnvsTakeTheArgmaxAndTheHighLevelSkipsThem) {
  auto f = test::point_reach();
  torch::manual_seed(0);
  Policy policy = small_point_policy(3);
  Collector collector(f.model, f.task, 4, 2, 1);
  const Rollout r = collector.collect(*policy, 30, true, true, 3);
  for (int t = 0; t < 30; ++t) {
    for (int b = 0; b < 4; ++b) {
      EXPECT_EQ(r.options_sampled[t * 4 + b].item<bool>(), b >= 3);
    }
  }
  {
    torch::NoGradGuard no_grad;
    const EvalMode eval_mode(*policy);
    const torch::Tensor argmax =
        policy->option_logits(r.observations, r.prev_options).argmax(-1);
    const torch::Tensor rows = torch::arange(120).remainder(4) < 3;
    EXPECT_TRUE(r.options.index({rows}).equal(argmax.index({rows})));
    // The sampled environment does not always agree with the argmax.
    EXPECT_FALSE(r.options.index({~rows}).equal(argmax.index({~rows})));
  }
  EXPECT_THROW(collector.collect(*policy, 5, true, true, 5),
               std::invalid_argument);

  const Rollout all_argmax = collector.collect(*policy, 30, true, true, 4);
  std::vector<torch::Tensor> high_before, low_before;
  for (const auto& t : policy->high_level_parameters())
    high_before.push_back(t.detach().clone());
  for (const auto& t : policy->low_level_parameters())
    low_before.push_back(t.detach().clone());
  PpoConfig ppo_config;
  ppo_config.minibatch = 60;
  ppo_config.epochs = 2;
  Ppo ppo(policy, ppo_config);
  ppo.update(all_argmax, all_argmax.env_rewards, 0.0);
  const auto high = policy->high_level_parameters();
  for (size_t i = 0; i < high.size(); ++i) {
    EXPECT_TRUE(high[i].equal(high_before[i])) << "high-level tensor " << i;
  }
  bool low_moved = false;
  const auto low = policy->low_level_parameters();
  for (size_t i = 0; i < low.size(); ++i) {
    low_moved |= !low[i].equal(low_before[i]);
  }
  EXPECT_TRUE(low_moved);
}

// Five environments in slices of 2, 2 and 1: any thread count gives the same
// rollouts and normaliser, the slices run side by side.
TEST(Collector, GivesTheSameRolloutsWithAnyThreadCount) {
  auto f = test::point_reach();
  std::vector<Rollout> rollouts;
  std::vector<torch::Tensor> normalized;
  for (int threads : {1, 2, 3, 8}) {
    torch::manual_seed(0);
    Policy policy = small_point_policy(2);
    Collector collector(f.model, f.task, 5, 2, 7, threads);
    EXPECT_EQ(collector.slices(), 3);
    collector.collect(*policy, 70, true, true, 1);
    rollouts.push_back(collector.collect(*policy, 40, true, true, 1));
    normalized.push_back(policy->normalize(torch::ones({1, 2})));
  }
  for (size_t i = 1; i < rollouts.size(); ++i) {
    SCOPED_TRACE("thread count " + std::to_string(i));
    test::expect_same_rollouts(rollouts[0], rollouts[i]);
    EXPECT_TRUE(normalized[0].equal(normalized[i]));
  }
  // The horizon is 50: every environment's second episode ended in it.
  EXPECT_EQ(rollouts[0].episode_lengths, (std::vector<int>(5, 50)));
}

// Environment i starts from the same state whatever the slicing (its seed
// is the batch's), and a slice draws from its own stream.
TEST(Collector, SeedsEachEnvironmentAsTheWholeBatchWould) {
  auto f = test::point_reach();
  torch::manual_seed(0);
  Policy policy = small_point_policy(2);
  Collector whole(f.model, f.task, 4, 4, 3), sliced(f.model, f.task, 4, 1, 3);
  const Rollout a = whole.collect(*policy, 1, false, true);
  const Rollout b = sliced.collect(*policy, 1, false, true);
  EXPECT_TRUE(a.observations.equal(b.observations));
  EXPECT_FALSE(a.actions.equal(b.actions));
}

// The normaliser holds still during a rollout and takes in its observations
// after it: updating it changes nothing the rollout saw.
TEST(Collector, UpdatesTheNormaliserAfterTheRollout) {
  auto f = test::point_reach();
  std::vector<Rollout> rollouts;
  std::vector<Policy> policies;
  for (bool update : {true, false}) {
    torch::manual_seed(0);
    policies.push_back(small_point_policy(2));
    Collector collector(f.model, f.task, 2, 1, 3);
    rollouts.push_back(collector.collect(*policies.back(), 20, update, true));
  }
  test::expect_same_rollouts(rollouts[0], rollouts[1]);
  const torch::Tensor probe = torch::tensor({{0.5f, -0.25f}});
  EXPECT_FALSE(
      policies[0]->normalize(probe).equal(policies[1]->normalize(probe)));
}

// A collector saved and loaded into another of the same slicing goes on
// with the same rollouts; another slicing is refused by name.
TEST(Collector, ResumesFromItsStateAndRefusesAnotherSlicing) {
  auto f = test::point_reach();
  torch::manual_seed(0);
  Policy policy = small_point_policy(2);
  Collector first(f.model, f.task, 3, 2, 5);
  first.collect(*policy, 30, false, true);
  torch::serialize::OutputArchive out;
  first.save(out);
  std::ostringstream bytes;
  out.save_to(bytes);
  const Rollout expected = first.collect(*policy, 30, false, true);

  auto archive = [&] {
    torch::serialize::InputArchive in;
    std::istringstream stream(bytes.str());
    in.load_from(stream);
    return in;
  };
  Collector second(f.model, f.task, 3, 2, 99);
  torch::serialize::InputArchive in = archive();
  second.load(in);
  test::expect_same_rollouts(expected,
                             second.collect(*policy, 30, false, true));

  Collector other(f.model, f.task, 3, 1, 5);
  torch::serialize::InputArchive again = archive();
  try {
    other.load(again);
    ADD_FAILURE() << "another slicing loaded";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("slices of 2"), std::string::npos)
        << e.what();
  }
}

// The high level's update runs beside the low level's and the critic's: any
// thread count gives the same weights and statistics, with some options
// argmax (rows the high level leaves out) and with an early stop on the KL.
TEST(Ppo, GivesTheSameUpdateWithAnyThreadCount) {
  auto f = test::point_reach();
  for (double target_kl : {0.0, 1e-9}) {
    std::vector<std::vector<torch::Tensor>> weights;
    std::vector<PpoStats> stats;
    for (int threads : {1, 2, 4}) {
      torch::manual_seed(0);
      Policy policy = small_point_policy(3);
      Collector collector(f.model, f.task, 4, 2, 1);
      const Rollout r = collector.collect(*policy, 60, true, true, 2);
      PpoConfig config;
      config.minibatch = 50;
      config.epochs = 3;
      config.target_kl = target_kl;
      Ppo ppo(policy, config, threads);
      at::Generator generator = at::detail::createCPUGenerator(5);
      stats.push_back(ppo.update(r, r.env_rewards, 0.0, generator));
      weights.emplace_back();
      for (const auto& t : policy->parameters())
        weights.back().push_back(t.detach().clone());
    }
    EXPECT_EQ(stats[0].epochs_run, target_kl > 0 ? 1 : 3);
    for (size_t i = 1; i < weights.size(); ++i) {
      SCOPED_TRACE("run " + std::to_string(i) + ", target_kl " +
                   std::to_string(target_kl));
      for (size_t k = 0; k < weights[0].size(); ++k)
        EXPECT_TRUE(weights[0][k].equal(weights[i][k])) << "tensor " << k;
      EXPECT_EQ(stats[0].epochs_run, stats[i].epochs_run);
      for (auto field :
           {&PpoStats::loss_high, &PpoStats::loss_low, &PpoStats::loss_value,
            &PpoStats::entropy_high, &PpoStats::entropy_low,
            &PpoStats::approx_kl, &PpoStats::clip_fraction,
            &PpoStats::explained_variance}) {
        EXPECT_EQ(stats[0].*field, stats[i].*field);
      }
    }
  }
}

// Trains on the point task; returns the deterministic evaluation return.
double train_point(PolicyKind kind, uint64_t seed, int iterations,
                   double* before = nullptr) {
  auto f = test::point_reach();
  torch::manual_seed(seed);
  PolicyConfig config;
  config.kind = kind;
  config.options = 2;
  config.embedding = 8;
  config.actor_hidden = {32, 32};
  config.critic_hidden = {32, 32};
  config.log_std = LogStd::kParameter;
  Policy policy = make_policy(2, 1, config);
  PpoConfig ppo_config;
  ppo_config.envs = 4;
  ppo_config.steps = 128;
  ppo_config.minibatch = 128;
  ppo_config.lr_low = ppo_config.lr_high = ppo_config.lr_critic = 1e-3;
  ppo_config.normalize_rewards = false;
  Ppo ppo(policy, ppo_config);
  Collector collector(f.model, f.task, ppo_config.envs, ppo_config.slice_envs,
                      seed);
  if (before)
    *before = evaluate_policy(*policy, f.model, f.task, 10, 99,
                              ActMode::kDeterministic)
                  .mean();
  for (int it = 0; it < iterations; ++it) {
    const Rollout r = collector.collect(*policy, ppo_config.steps, true, true);
    ppo.update(r, r.env_rewards, double(it) / iterations);
  }
  return evaluate_policy(*policy, f.model, f.task, 10, 99,
                         ActMode::kDeterministic)
      .mean();
}

// Measured over seeds 0-7 for each kind (30 iterations, rollouts in
// slices): untrained deterministic returns -27.4 to -20.0, trained -10.5 to
// -6.5, every run improving by at least 11.0. The bounds below leave a
// margin on both.
TEST(Ppo, FlatPolicyLearnsToReachTheGoal) {
  for (uint64_t seed : {1, 2}) {
    double before = 0;
    const double after = train_point(PolicyKind::kFlat, seed, 30, &before);
    EXPECT_GT(after, -15.0)
        << "seed " << seed << " (untrained " << before << ")";
    EXPECT_GT(after, before + 5.0) << "seed " << seed;
  }
}

TEST(Ppo, TwoLevelPolicyLearnsToReachTheGoal) {
  double before = 0;
  const double after = train_point(PolicyKind::kOption, 3, 30, &before);
  EXPECT_GT(after, -15.0) << "untrained " << before;
  EXPECT_GT(after, before + 5.0);
}

TEST(Ppo, OneSeedFixesTheRun) {
  EXPECT_EQ(train_point(PolicyKind::kOption, 7, 3),
            train_point(PolicyKind::kOption, 7, 3));
}

}  // namespace
}  // namespace hairl
