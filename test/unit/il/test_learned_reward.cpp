// A run's learned reward as a product: what it exports, the rewards it
// gives rollouts and demos, and runs that train on it.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "../../metrics_rows.h"
#include "hairl/il/adversarial_reward.h"
#include "hairl/il/learned_reward.h"
#include "hairl/il/successors.h"
#include "hairl/il/trainer.h"
#include "hairl/rl/collector.h"
#include "trainer_fixtures.h"

namespace hairl {
namespace {

using test::metrics_without_times;

// A rollout of `rows` steps with random observations, options and actions.
Rollout random_rollout(int rows, int observations, int actions, int options) {
  Rollout r;
  r.steps = rows;
  r.envs = 1;
  r.raw_observations = torch::randn({rows, observations}) * 2 + 1;
  r.observations = torch::randn({rows, observations});
  r.prev_options = torch::randint(0, options + 1, {rows}, torch::kLong);
  r.options = torch::randint(0, options, {rows}, torch::kLong);
  r.actions = torch::randn({rows, actions}) * 2;
  r.log_prob_high = -torch::rand({rows});
  r.log_prob_low = torch::randn({rows});
  r.terminated = torch::zeros({rows}, torch::kBool);
  r.terminated[rows - 1] = true;
  r.truncated = torch::zeros({rows}, torch::kBool);
  r.truncation_observations = torch::zeros({rows, observations});
  r.last_observations = torch::randn({1, observations});
  return r;
}

// AIRL's policy reward takes D's logit f - (tau_H log pi_H + tau log pi_L)
// or, with airl_reward f, f alone; what it exports is f either way.
TEST(LearnedReward, AirlsRewardFormsAndItsExportedF) {
  torch::manual_seed(0);
  const test::TaskFixture fixture = test::load_task("hopper");
  const ControlLimits limits(*fixture.model);
  TrainerConfig config = tiny_config("hairl");
  config.policy.kind = PolicyKind::kOption;
  config.airl_temperature = 0.3;
  config.airl_option_temperature = 0.7;
  const Policy policy = make_policy(11, 3, config.policy);
  const Rollout rollout = random_rollout(12, 11, 3, 4);
  for (AirlRewardForm form :
       {AirlRewardForm::kLogit, AirlRewardForm::kF, AirlRewardForm::kD}) {
    SCOPED_TRACE(enum_name(form));
    config.airl_reward = form;
    const auto reward =
        AdversarialReward::make(Imitation::kAirl, config, policy, limits);
    RewardCheckpoint exported = reward->exported("hopper", "hairl", 7);
    EXPECT_EQ(exported.form, form == AirlRewardForm::kD ? RewardForm::kSigmoid
                                                        : RewardForm::kF);
    EXPECT_EQ(exported.options(), 4);
    EXPECT_EQ(exported.training_steps, 7u);
    const torch::Tensor f = exported.discriminator->forward(
        rollout.observations, rollout.prev_options, rollout.options,
        limits.clip(rollout.actions));
    const torch::Tensor logit =
        f - (0.7 * rollout.log_prob_high + 0.3 * rollout.log_prob_low);
    const torch::Tensor expected = form == AirlRewardForm::kF ? f
                                   : form == AirlRewardForm::kD
                                       ? logit.sigmoid()
                                       : logit;
    EXPECT_TRUE(
        torch::allclose(reward->rewards(rollout), expected, 1e-6, 1e-6));
  }
}

// discriminator.shaped: the policy is paid the shaped f's logit,
// g + gamma h(S') - h(S) - log pi, S' each step's successor
// (test_successors.cpp); the export is g alone.
TEST(LearnedReward, AShapedRewardPaysTheShapedFAndExportsG) {
  torch::manual_seed(0);
  const test::TaskFixture fixture = test::load_task("hopper");
  const ControlLimits limits(*fixture.model);
  TrainerConfig config = tiny_config("hairl");
  config.policy.kind = PolicyKind::kOption;
  config.airl_reward = AirlRewardForm::kLogit;
  config.airl_temperature = 0.3;
  config.airl_option_temperature = 0.7;
  config.discriminator.shaped = true;
  const Policy policy = make_policy(11, 3, config.policy);
  // Two environments, 6 steps each: one episode ends mid-rollout, one is
  // cut by the time limit, and the last steps stay open.
  Rollout rollout = random_rollout(12, 11, 3, 4);
  rollout.steps = 6;
  rollout.envs = 2;
  rollout.terminated.zero_();
  rollout.terminated[5] = true;
  rollout.truncated[6] = true;
  rollout.truncation_observations[6] = torch::randn({11});
  rollout.last_observations = torch::randn({2, 11});
  const auto reward =
      AdversarialReward::make(Imitation::kAirl, config, policy, limits);
  RewardCheckpoint exported = reward->exported("hopper", "hairl", 7);
  EXPECT_TRUE(exported.discriminator->config().shaped);
  torch::NoGradGuard no_grad;
  const torch::Tensor g = exported.discriminator->forward(
      rollout.observations, rollout.prev_options, rollout.options,
      limits.clip(rollout.actions));
  const Successors next = rollout_successors(rollout);
  const torch::Tensor shaping = exported.discriminator->shaping(
      rollout.observations, next.observations, next.ended, config.ppo.gamma);
  EXPECT_GT(shaping.abs().min().item<float>(), 0);
  const torch::Tensor expected =
      g + shaping - (0.7 * rollout.log_prob_high + 0.3 * rollout.log_prob_low);
  EXPECT_TRUE(torch::allclose(reward->rewards(rollout), expected, 1e-5, 1e-5));
  // The reward a PPO run on reward.pt is paid is g's, without h.
  LearnedReward learned(exported);
  const torch::Tensor executed = limits.clip(rollout.actions);
  const ObservationNormalizer& own = exported.normalizer;
  const torch::Tensor g_own = exported.discriminator->forward(
      own.normalize(rollout.raw_observations), rollout.prev_options,
      rollout.options, executed);
  EXPECT_TRUE(torch::allclose(
      learned.rewards(rollout, executed, config.ppo.gamma), g_own, 1e-5, 1e-5));
  // With reward_potential, g + gamma h(S') - h(S), the raw successors seen
  // through the reward's own normaliser: row t * B + b's is row (t+1) * B
  // + b, the final state where the time limit cut, S_T after the last step;
  // none after a termination.
  rollout.raw_truncation_observations = torch::zeros({12, 11});
  rollout.raw_truncation_observations[6] = torch::randn({11}) * 3;
  rollout.raw_last_observations = torch::randn({2, 11}) * 3;
  const LearnedReward with_h(exported, true);
  const torch::Tensor got = with_h.rewards(rollout, executed, 0.9);
  for (int row = 0; row < 12; ++row) {
    SCOPED_TRACE(row);
    const int t = row / 2, b = row % 2;
    const torch::Tensor raw_next = row == 6
                                       ? rollout.raw_truncation_observations[6]
                                   : t == 5 ? rollout.raw_last_observations[b]
                                            : rollout.raw_observations[row + 2];
    const torch::Tensor one =
        exported.discriminator->shaping(
            own.normalize(rollout.raw_observations[row].unsqueeze(0)),
            own.normalize(raw_next.unsqueeze(0)), torch::tensor({row == 5}),
            0.9) +
        g_own[row];
    EXPECT_NEAR(got[row].item<float>(), one.item<float>(), 1e-5);
  }
  EXPECT_GT((got - g_own).abs().min().item<float>(), 0);
}

// A reward checkpoint of a random f over 4 options (or flat) and a
// normaliser of its own.
RewardCheckpoint random_reward(int options, RewardForm form, bool absorbing) {
  RewardCheckpoint r;
  r.task = "hopper";
  r.algo = options > 0 ? "hairl" : "airl";
  r.form = form;
  r.observation_size = 11;
  r.action_size = 3;
  r.absorbing = absorbing;
  DiscriminatorConfig config;
  config.hidden = {16};
  r.discriminator = Discriminator(11, 3, options, config);
  {
    torch::NoGradGuard no_grad;
    r.discriminator->absorbing().fill_(-0.25);
  }
  r.normalizer = {torch::randn({11}, torch::kDouble),
                  torch::rand({11}, torch::kDouble) + 0.5,
                  torch::full({1}, 10.0, torch::kDouble)};
  return r;
}

TEST(LearnedReward, RewardsRawObservationsThroughItsOwnNormaliser) {
  torch::manual_seed(1);
  const test::TaskFixture fixture = test::load_task("hopper");
  const ControlLimits limits(*fixture.model);
  const Rollout rollout = random_rollout(10, 11, 3, 4);
  const torch::Tensor executed = limits.clip(rollout.actions);
  for (RewardForm form :
       {RewardForm::kF, RewardForm::kSigmoid, RewardForm::kSoftplus}) {
    SCOPED_TRACE(enum_name(form));
    RewardCheckpoint checkpoint = random_reward(4, form, true);
    const LearnedReward reward(checkpoint);
    const torch::Tensor f = checkpoint.discriminator->forward(
        checkpoint.normalizer.normalize(rollout.raw_observations),
        rollout.prev_options, rollout.options, executed);
    const torch::Tensor step = form == RewardForm::kF ? f
                               : form == RewardForm::kSigmoid
                                   ? f.sigmoid()
                                   : torch::softplus(f);
    const torch::Tensor got = reward.rewards(rollout, executed, 0.99);
    EXPECT_TRUE(
        torch::allclose(got.narrow(0, 0, 9), step.narrow(0, 0, 9), 1e-5, 1e-5));
    // The terminal step also gets the absorbing state's reward forever.
    const double absorbing = form == RewardForm::kF ? -0.25
                             : form == RewardForm::kSigmoid
                                 ? 1 / (1 + std::exp(0.25))
                                 : std::log1p(std::exp(-0.25));
    EXPECT_NEAR(reward.absorbing_reward().item<double>(), absorbing, 1e-6);
    EXPECT_NEAR(got[9].item<double>(), step[9].item<double>() + 99 * absorbing,
                1e-3);
  }
  // Without absorbing states a termination adds nothing.
  const LearnedReward plain(random_reward(4, RewardForm::kF, false));
  EXPECT_EQ(plain.absorbing_reward().item<double>(), 0.0);
  EXPECT_TRUE(plain.rewards(rollout, executed, 0.99)
                  .equal(plain.step_rewards(rollout.raw_observations,
                                            rollout.prev_options,
                                            rollout.options, executed)));
}

TEST(LearnedReward, RefusesAPolicyOrTaskItDoesNotFit) {
  const LearnedReward options(random_reward(4, RewardForm::kF, false));
  const LearnedReward flat(random_reward(0, RewardForm::kF, false));
  EXPECT_NO_THROW(options.check_compatible("r.pt", "hopper", 11, 3, true, 4));
  EXPECT_NO_THROW(flat.check_compatible("r.pt", "hopper", 11, 3, true, 4));
  EXPECT_NO_THROW(flat.check_compatible("r.pt", "hopper", 11, 3, false, 1));
  const auto refusal = [](const LearnedReward& r, const std::string& task,
                          int obs, int act, bool option_policy, int n) {
    try {
      r.check_compatible("r.pt", task, obs, act, option_policy, n);
    } catch (const CheckpointError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal(options, "walker2d", 17, 6, true, 4)
                .find("reward 'r.pt' is for hopper (11 observations, 3 "
                      "actions); expected walker2d (17 observations, 6 "
                      "actions)"),
            std::string::npos);
  EXPECT_NE(refusal(options, "hopper", 11, 3, false, 1)
                .find("defined over 4 options"),
            std::string::npos);
  EXPECT_NE(refusal(options, "hopper", 11, 3, true, 2)
                .find("expected a policy of 2 options"),
            std::string::npos);
  // A reward learned without a potential has none to give (the trainer
  // refuses reward_potential for it by name: APpoRunTrainsOnAnotherRunsReward).
  EXPECT_THROW(LearnedReward(random_reward(4, RewardForm::kF, false), true),
               std::logic_error);
}

TEST(LearnedReward, ScoresDemoEpisodesAndRanksThem) {
  torch::manual_seed(2);
  const test::TaskFixture fixture = test::load_task("hopper");
  const ControlLimits limits(*fixture.model);
  Demonstrations demos = scripted_demos("hopper", 3, 40);
  const LearnedReward flat(random_reward(0, RewardForm::kF, true));
  const std::vector<EpisodeScore> scores =
      score_episodes(flat, demos, limits, nullptr);
  ASSERT_EQ(scores.size(), 3u);
  for (size_t e = 0; e < scores.size(); ++e) {
    const DemoEpisode& episode = demos.episodes[e];
    const int64_t length = episode.length();
    // The raw float64 observations, as a run normalises its demos.
    const torch::Tensor raw =
        torch::from_blob(const_cast<double*>(episode.observations.data()),
                         {length, episode.observations.cols()}, torch::kDouble);
    const torch::Tensor zeros = torch::zeros({length}, torch::kLong);
    const double sum =
        flat.step_rewards(raw, zeros, zeros,
                          limits.clip(demo_tensor(episode.actions)))
            .to(torch::kDouble)
            .sum()
            .item<double>();
    EXPECT_NEAR(scores[e].learned_return, sum, 1e-9);
    EXPECT_DOUBLE_EQ(scores[e].true_return, episode.total_reward());
    EXPECT_EQ(scores[e].length, length);
  }
  // A reward over options takes the episodes' labels, refuses labels out of
  // its range, and an unlabelled episode needs a policy to decode them.
  const LearnedReward options(random_reward(4, RewardForm::kF, false));
  try {
    score_episodes(options, demos, limits, nullptr);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'scripted#0' has no option labels"),
              std::string::npos)
        << e.what();
  }
  for (DemoEpisode& e : demos.episodes) {
    e.options.assign(static_cast<size_t>(e.length()), 2);
  }
  EXPECT_TRUE(
      score_episodes(options, demos, limits, nullptr)[0].options_from_labels);
  demos.episodes[1].options[0] = 4;
  EXPECT_THROW(score_episodes(options, demos, limits, nullptr),
               std::invalid_argument);
  Demonstrations walker = scripted_demos("walker2d", 1, 10);
  EXPECT_THROW(score_episodes(flat, walker, limits, nullptr),
               std::invalid_argument);
}

TEST(LearnedReward, RankCorrelationIsSpearmans) {
  EXPECT_DOUBLE_EQ(rank_correlation({1, 2, 3, 4}, {10, 20, 30, 45}), 1.0);
  EXPECT_DOUBLE_EQ(rank_correlation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  // Ties take their mean rank: ranks (0.5, 0.5, 2) against (0, 1, 2).
  EXPECT_NEAR(rank_correlation({1, 1, 2}, {1, 2, 3}), 1.5 / std::sqrt(3.0),
              1e-12);
  EXPECT_TRUE(std::isnan(rank_correlation({1}, {2})));
  EXPECT_TRUE(std::isnan(rank_correlation({1, 1, 1}, {1, 2, 3})));
  EXPECT_TRUE(std::isnan(rank_correlation({1, NAN, 3}, {1, 2, 3})));
  EXPECT_THROW(rank_correlation({1, 2, 3}, {1, 2}), std::invalid_argument);
}

// Every adversarial run writes reward.pt at its checkpoints; option_ppo
// trains a fresh policy on it without demos, resumes bit for bit without
// the file (the state keeps it), and refuses a reward that does not fit.
TEST(LearnedReward, APpoRunTrainsOnAnotherRunsReward) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  const std::string source = fresh_dir("reward_source");
  std::atomic<bool> stop{false};
  {
    TrainerConfig config = tiny_config("hairl");
    config.iterations = 2;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, source);
    run_training(trainer, stop, nullptr);
    // The exported normaliser is the policy's, as f saw observations.
    const LearnedReward reward(load_reward(trainer.files().reward));
    EXPECT_EQ(reward.checkpoint().algo, "hairl");
    EXPECT_EQ(reward.checkpoint().options(), 4);
    const torch::Tensor raw = demo_tensor(demos.episodes[0].observations);
    EXPECT_TRUE(reward.checkpoint().normalizer.normalize(raw).equal(
        trainer.policy()->normalize(raw)));
  }
  const std::string copy = fresh_dir("reward_copy") + ".pt";
  std::filesystem::copy_file(source + "/reward.pt", copy);
  TrainerConfig config = tiny_config("option_ppo");
  config.reward = copy;
  const std::string whole = fresh_dir("ppo_whole");
  const std::string killed = fresh_dir("ppo_killed");
  {
    Trainer trainer(config, Demonstrations(), HAIRL_MODEL_DIR, whole);
    run_training(trainer, stop, [](const TrainerProgress& p) {
      EXPECT_TRUE(std::isfinite(p.imitation_reward));
      EXPECT_TRUE(std::isnan(p.expert_accuracy));  // no discriminator
    });
    EXPECT_EQ(trainer.demo_steps(), 0);
    EXPECT_FALSE(std::filesystem::exists(trainer.files().reward));
  }
  {
    Trainer trainer(config, Demonstrations(), HAIRL_MODEL_DIR, killed);
    for (int i = 0; i < 3; ++i) trainer.iterate();
  }
  std::filesystem::remove(copy);
  std::unique_ptr<Trainer> resumed = Trainer::resume(killed, HAIRL_MODEL_DIR);
  EXPECT_EQ(resumed->iteration(), 2);
  run_training(*resumed, stop, nullptr);
  EXPECT_EQ(metrics_without_times(whole), metrics_without_times(killed));

  // Misfits are refused by name before a run folder is made.
  config.reward = source + "/reward.pt";
  TrainerConfig flat = config;
  flat.algo = "ppo";
  const std::string refused = fresh_dir("ppo_refused");
  try {
    Trainer(flat, Demonstrations(), HAIRL_MODEL_DIR, refused);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("is defined over 4 options"),
              std::string::npos)
        << e.what();
  }
  TrainerConfig walker = config;
  walker.task = "walker2d";
  try {
    Trainer(walker, Demonstrations(), HAIRL_MODEL_DIR, refused);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("is for hopper"), std::string::npos)
        << e.what();
  }
  TrainerConfig potential = config;
  potential.reward_potential = true;
  try {
    Trainer(potential, Demonstrations(), HAIRL_MODEL_DIR, refused);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("has no potential h"),
              std::string::npos)
        << e.what();
  }
  TrainerConfig none = config;
  none.reward.clear();
  try {
    Trainer(none, Demonstrations(), HAIRL_MODEL_DIR, refused);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trains on a learned reward"),
              std::string::npos)
        << e.what();
  }
  TrainerConfig policy_file = config;
  policy_file.reward = source + "/policy.pt";
  try {
    Trainer(policy_file, Demonstrations(), HAIRL_MODEL_DIR, refused);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("not a hairl reward"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(refused));
}

// discriminator.state_only: a run learns f(S, Z, Z') (the gradient
// penalty on the states alone) and exports a reward the actions do not
// move.
TEST(LearnedReward, AStateOnlyRunExportsARewardOfStatesAndOptions) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  TrainerConfig config = tiny_config("hairl");
  config.iterations = 2;
  config.discriminator.state_only = true;
  const std::string dir = fresh_dir("state_only");
  Trainer trainer(config, demos, HAIRL_MODEL_DIR, dir);
  std::atomic<bool> stop{false};
  run_training(trainer, stop, [](const TrainerProgress& p) {
    if (p.iteration == 1) {
      EXPECT_TRUE(std::isfinite(p.discriminator_loss));
    }
  });
  const LearnedReward reward(load_reward(trainer.files().reward));
  EXPECT_TRUE(reward.checkpoint().discriminator->config().state_only);
  const torch::Tensor raw = demo_tensor(demos.episodes[0].observations);
  const int64_t rows = raw.size(0);
  const torch::Tensor prev = torch::full({rows}, 4, torch::kLong);
  const torch::Tensor option = torch::zeros({rows}, torch::kLong);
  EXPECT_TRUE(reward.step_rewards(raw, prev, option, torch::zeros({rows, 3}))
                  .equal(reward.step_rewards(raw, prev, option,
                                             torch::ones({rows, 3}))));
}

// A shaped run trains h beside g and saves both in reward.pt, whose reward
// scores g alone (its resume: Trainer.ResumesAKilledRunToTheSameResult);
// option_ppo with reward_potential is paid the whole f by it, which differs.
TEST(LearnedReward, AShapedRunSavesItsPotentialInTheReward) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  TrainerConfig config = tiny_config("hairl");
  config.iterations = 2;
  config.discriminator.shaped = true;
  const std::string dir = fresh_dir("shaped");
  Trainer trainer(config, demos, HAIRL_MODEL_DIR, dir);
  std::atomic<bool> stop{false};
  run_training(trainer, stop, [](const TrainerProgress& p) {
    if (p.iteration == 1) {
      EXPECT_TRUE(std::isfinite(p.discriminator_loss));
    }
  });
  const RewardCheckpoint reward = load_reward(trainer.files().reward);
  EXPECT_TRUE(reward.discriminator->config().shaped);
  EXPECT_TRUE(reward.discriminator->named_parameters().contains(
      "potential.layers.0.weight"))
      << "h is saved";
  std::vector<double> paid[2];
  for (bool potential : {false, true}) {
    TrainerConfig ppo = tiny_config("option_ppo");
    ppo.reward = trainer.files().reward;
    ppo.reward_potential = potential;
    ppo.iterations = 1;
    Trainer on_reward(ppo, Demonstrations(), HAIRL_MODEL_DIR,
                      fresh_dir(potential ? "on_f" : "on_g"));
    run_training(on_reward, stop, [&](const TrainerProgress& p) {
      paid[potential].push_back(p.imitation_reward);
    });
  }
  ASSERT_EQ(paid[0].size(), 1u);
  ASSERT_EQ(paid[1].size(), 1u);
  EXPECT_TRUE(std::isfinite(paid[1][0]));
  EXPECT_NE(paid[0][0], paid[1][0]);
}

}  // namespace
}  // namespace hairl
