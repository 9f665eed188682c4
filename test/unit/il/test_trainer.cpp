// The trainer's mechanics: every algo, what each setting does to a run.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hairl/il/estep.h"
#include "hairl/il/trainer.h"
#include "hairl/io/checked_file.h"
#include "hairl/io/checkpoint.h"
#include "trainer_fixtures.h"

namespace hairl {
namespace {

TEST(Trainer, RefusesDemosOfAnotherTask) {
  const Demonstrations walker = scripted_demos("walker2d", 1, 20);
  EXPECT_THROW(Trainer(tiny_config("hairl"), walker, HAIRL_MODEL_DIR,
                       fresh_dir("wrong_task")),
               std::invalid_argument);
  Demonstrations empty;
  empty.task = "hopper";
  EXPECT_THROW(
      Trainer(tiny_config("hairl"), empty, HAIRL_MODEL_DIR, fresh_dir("none")),
      std::invalid_argument);
  // An episode without a step (terminal at its first observation) is named.
  Demonstrations stepless = scripted_demos("hopper", 2, 20);
  stepless.episodes[1].observations.resize(0, stepless.observation_size);
  stepless.episodes[1].actions.resize(0, stepless.action_size);
  stepless.episodes[1].rewards.resize(0);
  try {
    Trainer(tiny_config("hairl"), stepless, HAIRL_MODEL_DIR,
            fresh_dir("stepless"));
    ADD_FAILURE() << "an episode without a step was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'scripted#1' has no step"),
              std::string::npos)
        << e.what();
  }
}

// Demos that never end by termination against a policy that falls: the
// discriminator learns that the absorbing state is the policy's, so with the
// paper's logit reward ending an episode costs; without absorbing it is 0.
TEST(Trainer, LearnsThatFallingIsThePolicys) {
  Demonstrations demos = scripted_demos("hopper", 2, 60);
  for (DemoEpisode& e : demos.episodes) e.terminated = false;
  for (const bool absorbing : {true, false}) {
    SCOPED_TRACE(absorbing);
    TrainerConfig config = tiny_config("hairl");
    config.airl_reward = AirlRewardForm::kLogit;
    config.absorbing = absorbing;
    config.discriminator_every = 1;
    config.discriminator_epochs = 5;
    config.iterations = 3;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR,
                    fresh_dir("absorbing" + std::to_string(absorbing)));
    std::atomic<bool> stop{false};
    std::vector<double> absorbing_rewards;
    run_training(trainer, stop, [&](const TrainerProgress& p) {
      absorbing_rewards.push_back(p.absorbing_reward);
    });
    ASSERT_EQ(absorbing_rewards.size(), 3u);
    if (absorbing) {
      // Starts at logit 0 and falls with every update.
      EXPECT_LT(absorbing_rewards[0], 0.0);
      EXPECT_LT(absorbing_rewards[2], absorbing_rewards[0]);
    } else {
      for (double r : absorbing_rewards) EXPECT_TRUE(std::isnan(r));
    }
  }
}

// The log-std bound follows its schedule, and the saved policy carries it.
TEST(Trainer, AnnealsTheLogStdBound) {
  TrainerConfig config = tiny_config("hairl");
  config.policy.log_std_max = 0.0;
  config.log_std_max_drop = 2.0;
  config.iterations = 4;
  Trainer trainer(config, scripted_demos("hopper", 2, 60), HAIRL_MODEL_DIR,
                  fresh_dir("anneal"));
  std::atomic<bool> stop{false};
  std::vector<double> bounds;
  run_training(trainer, stop, [&](const TrainerProgress&) {
    bounds.push_back(trainer.policy()->config().log_std_max);
  });
  EXPECT_EQ(bounds, (std::vector<double>{0.0, -0.5, -1.0, -1.5}));
  EXPECT_DOUBLE_EQ(
      load_policy(trainer.files().policy).policy->config().log_std_max, -1.5);
  EXPECT_THROW(trainer.policy()->set_log_std_max(-30.0), std::invalid_argument);
  config.log_std_max_drop = -0.5;  // would raise the bound
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config.log_std_max_drop = 25.0;  // below log_std_min
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

// The warm start's behaviour cloning fits the low level's std to the demos'
// residual, unless bc_pretrain_fits_std is false: then only the means move and
// the std stays near where it starts.
TEST(Trainer, WarmStartFitsTheStdOnlyWhenAsked) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  const DemoMatrix& first = demos.episodes[0].observations;
  const torch::Tensor observations = demo_tensor(first);
  const auto mean_log_std = [&](int epochs, bool fits_std) {
    TrainerConfig config = tiny_config("hairl");
    config.policy.log_std_max = -1.0;
    config.policy.log_std_init = -0.5;
    config.bc_pretrain_epochs = epochs;
    config.bc_pretrain_fits_std = fits_std;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, fresh_dir("warm_std"));
    torch::NoGradGuard no_grad;
    Policy policy = trainer.policy();
    const torch::Tensor option = torch::zeros({first.rows()}, torch::kLong);
    return policy->action_distribution(policy->normalize(observations), option)
        .log_std.mean()
        .item<double>();
  };
  const double start = mean_log_std(0, true);
  const double fitted = mean_log_std(300, true);
  const double kept = mean_log_std(300, false);
  RecordProperty("log_std", std::to_string(start) + " " +
                                std::to_string(fitted) + " " +
                                std::to_string(kept));
  EXPECT_LT(fitted, start - 0.5);
  EXPECT_NEAR(kept, start, 0.2);
}

// bc_pretrain_after delays the warm start: the policy rolls out unchanged for
// that many iterations, and the next one starts by cloning the demos (its row
// carries the cloning's loss, and the fitted std has shrunk).
TEST(Trainer, ADelayedWarmStartClonesTheDemosAfterItsIterations) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  const torch::Tensor observations =
      demo_tensor(demos.episodes[0].observations);
  TrainerConfig config = tiny_config("hairl");
  config.bc_pretrain_epochs = 300;
  config.bc_pretrain_after = 2;
  Trainer trainer(config, demos, HAIRL_MODEL_DIR, fresh_dir("warm_later"));
  // A budget that would end before it is refused.
  EXPECT_THROW(trainer.set_iterations(config.bc_pretrain_after),
               std::invalid_argument);
  const auto mean_log_std = [&] {
    torch::NoGradGuard no_grad;
    Policy policy = trainer.policy();
    const torch::Tensor option =
        torch::zeros({observations.size(0)}, torch::kLong);
    return policy->action_distribution(policy->normalize(observations), option)
        .log_std.mean()
        .item<double>();
  };
  const double start = mean_log_std();
  std::vector<double> bc_losses;
  for (int i = 0; i < 2; ++i) bc_losses.push_back(trainer.iterate().bc_loss);
  const double before = mean_log_std();
  bc_losses.push_back(trainer.iterate().bc_loss);
  RecordProperty("log_std", std::to_string(start) + " " +
                                std::to_string(before) + " " +
                                std::to_string(mean_log_std()));
  EXPECT_TRUE(std::isnan(bc_losses[0]) && std::isnan(bc_losses[1]));
  EXPECT_TRUE(std::isfinite(bc_losses[2]));
  EXPECT_NEAR(before, start, 0.2);  // two PPO updates, no cloning
  EXPECT_LT(mean_log_std(), start - 0.5);
  config.bc_pretrain_after = config.iterations;  // would never run
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config.bc_pretrain_after = -1;
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

// bc_interleave_epochs clones the demos after every PPO update: the policy's
// mean actions end nearer the demos' than PPO alone leaves them.
TEST(Trainer, InterleavedCloningPullsTheMeansToTheDemos) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  const torch::Tensor observations =
      demo_tensor(demos.episodes[0].observations);
  const torch::Tensor actions = demo_tensor(demos.episodes[0].actions);
  const auto action_error = [&](int epochs) {
    TrainerConfig config = tiny_config("airl");  // flat: one mean per state
    config.bc_interleave_epochs = epochs;
    config.iterations = 4;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR,
                    fresh_dir("interleave" + std::to_string(epochs)));
    std::atomic<bool> stop{false};
    run_training(trainer, stop, [&](const TrainerProgress& p) {
      EXPECT_EQ(std::isfinite(p.bc_loss), epochs > 0);
    });
    torch::NoGradGuard no_grad;
    Policy policy = trainer.policy();
    const torch::Tensor option = torch::zeros({actions.size(0)}, torch::kLong);
    const torch::Tensor mean =
        policy->action_distribution(policy->normalize(observations), option)
            .mean;
    return (mean.clamp(-1, 1) - actions.clamp(-1, 1))
        .pow(2)
        .mean()
        .item<double>();
  };
  const double alone = action_error(0);
  const double cloned = action_error(5);
  RecordProperty("action_mse",
                 std::to_string(alone) + " " + std::to_string(cloned));
  EXPECT_LT(cloned, 0.5 * alone);
}

// discriminator_max_accuracy stops an update once the discriminator tells
// that share of its samples apart: a bound near chance stops whole updates
// (no epoch, so no loss), unless discriminator_min_epochs makes every update
// run some; without the bound every update trains.
TEST(Trainer, StopsTheDiscriminatorAtItsAccuracyBound) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  struct Case {
    std::string algo, gate;
    double bound;
    int min_epochs;
  };
  // GAIL's discriminator: AIRL's D starts near chance under log pi's offset.
  for (const Case& c :
       {Case{"hgail", "d", 0.6, 0}, Case{"hgail", "d", 0.6, 1},
        Case{"hgail", "d", 1.0, 0}, Case{"hgail", "d_and_f", 0.6, 0}}) {
    const std::string name = c.algo + c.gate + std::to_string(c.bound) +
                             std::to_string(c.min_epochs);
    SCOPED_TRACE(name);
    const double bound = c.bound;
    const int min_epochs = c.min_epochs;
    TrainerConfig config = tiny_config(c.algo);
    config.discriminator_every = 1;
    config.discriminator_epochs = 5;
    config.discriminator_max_accuracy = bound;
    config.discriminator_gate = parse_enum<DiscriminatorGate>(c.gate, "gate");
    config.discriminator_min_epochs = min_epochs;
    config.iterations = 4;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, fresh_dir("gate" + name));
    std::atomic<bool> stop{false};
    int stopped = 0;
    run_training(trainer, stop, [&](const TrainerProgress& p) {
      ASSERT_TRUE(std::isfinite(p.expert_accuracy));
      ASSERT_TRUE(std::isfinite(p.f_accuracy));
      if (std::isnan(p.discriminator_loss)) {
        ++stopped;
        const double d = (p.expert_accuracy + p.policy_accuracy) / 2;
        EXPECT_GE(d, bound);
        if (c.gate == "d_and_f") {
          EXPECT_GE(p.f_accuracy, bound);
        }
      }
    });
    if (bound < 1 && min_epochs == 0) {
      EXPECT_GE(stopped, 1);
    } else {
      EXPECT_EQ(stopped, 0);
    }
  }
  TrainerConfig config;
  config.discriminator_max_accuracy = 0.5;  // chance: would never train
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config = TrainerConfig();
  config.discriminator_min_epochs = config.discriminator_epochs + 1;
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config = TrainerConfig();
  config.discriminator_replay = -1;
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

// A policy with a tiny std gives its own actions a high log pi and the
// expert's a low one, so AIRL's D tells them apart whatever f is: the d gate
// then stops the first update, while d_and_f trains f until f alone
// separates the samples too.
TEST(Trainer, TheDAndFGateTrainsFWhileLogPiAloneSeparates) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  for (const std::string gate : {"d", "d_and_f"}) {
    SCOPED_TRACE(gate);
    TrainerConfig config = tiny_config("hairl");
    config.policy.log_std_init = config.policy.log_std_max = -6;
    config.discriminator_every = 1;
    config.discriminator_epochs = 3;
    config.discriminator_max_accuracy = 0.95;
    config.discriminator_gate = parse_enum<DiscriminatorGate>(gate, "gate");
    config.iterations = 3;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, fresh_dir("dandf" + gate));
    std::atomic<bool> stop{false};
    std::vector<TrainerProgress> log;
    run_training(trainer, stop,
                 [&](const TrainerProgress& p) { log.push_back(p); });
    ASSERT_EQ(log.size(), 3u);
    for (const TrainerProgress& p : log) {
      ASSERT_GE((p.expert_accuracy + p.policy_accuracy) / 2, 0.95);
      if (gate == "d") {
        EXPECT_TRUE(std::isnan(p.discriminator_loss));
      } else {
        EXPECT_TRUE(std::isfinite(p.discriminator_loss));
        EXPECT_LT(p.f_accuracy, 0.95);
      }
    }
  }
}

TEST(Trainer, EveryAlgorithmRunsAndWritesItsFiles) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  std::map<std::string, std::string> rewards;  // of the runs so far
  for (const std::string& algo : algorithm_names()) {
    SCOPED_TRACE(algo);
    TrainerConfig config = tiny_config(algo);
    config.iterations = 2;
    const Imitation imitation = algorithm(algo).imitation;
    const bool adversarial =
        imitation == Imitation::kAirl || imitation == Imitation::kGail;
    // ppo and option_ppo train on rewards the runs before them learned.
    if (imitation == Imitation::kNone) {
      config.reward = rewards.at(algo == "ppo" ? "airl" : "hairl");
    }
    const std::string dir = fresh_dir("algo_" + algo);
    Trainer trainer(config,
                    imitation == Imitation::kNone ? Demonstrations() : demos,
                    HAIRL_MODEL_DIR, dir);
    std::atomic<bool> stop{false};
    int calls = 0;
    run_training(trainer, stop, [&](const TrainerProgress& p) {
      ++calls;
      if (algorithm(algo).imitation == Imitation::kBc) {
        EXPECT_TRUE(std::isfinite(p.bc_loss));
        EXPECT_EQ(p.ppo.epochs_run, 0);  // no rollouts, no PPO
        EXPECT_EQ(p.env_steps, 0u);
        return;
      }
      EXPECT_GE(p.ppo.epochs_run, 1);
      EXPECT_TRUE(std::isfinite(p.ppo.loss_low));
      EXPECT_TRUE(std::isfinite(p.ppo.loss_value));
      if (p.iteration == 1) {
        EXPECT_EQ(std::isfinite(p.expert_accuracy), adversarial);
        EXPECT_TRUE(std::isfinite(p.imitation_reward));
      }
    });
    EXPECT_EQ(calls, 2);
    EXPECT_TRUE(trainer.done());
    for (const std::string& file :
         {trainer.files().state, trainer.files().policy, trainer.files().best,
          trainer.files().metrics, trainer.files().config}) {
      EXPECT_TRUE(std::filesystem::exists(file)) << file;
    }
    // The adversarial algos' learned reward, a product of the run.
    EXPECT_EQ(std::filesystem::exists(trainer.files().reward), adversarial);
    rewards[algo] = trainer.files().reward;
    EXPECT_EQ(trainer.policy()->num_options(),
              algorithm(algo).hierarchical ? 4 : 1);
    // An option policy's report has the sampled-options figures beside the
    // deterministic ones; a flat policy's has no options to sample.
    const Trainer::Report report = trainer.report(2);
    EXPECT_EQ(report.deterministic.returns.size(), 2u);
    const std::string text = test::read_text(trainer.files().result);
    EXPECT_NE(text.find("final_mean: "), std::string::npos);
    const bool hierarchical = algorithm(algo).hierarchical;
    EXPECT_EQ(report.sampled_options.returns.size(), hierarchical ? 2u : 0u);
    EXPECT_EQ(text.find("sampled_options_mean: ") != std::string::npos,
              hierarchical);
  }
}

}  // namespace
}  // namespace hairl
