// The trainer's configuration: defaults, refusals, task sections.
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

#include "hairl/il/trainer.h"
#include "trainer_fixtures.h"

namespace hairl {
namespace {

// A setting of a fixed set of values is refused by name, listing the set;
// every name reads into its value and is written back as it was read.
TEST(TrainerConfig, NamedSettingsReadAsTheirValues) {
  const auto read_refusal = [](const std::string& yaml) -> std::string {
    try {
      read_trainer_config(Config::from_string(yaml, "t.yaml"));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(read_refusal("e_step: guess"),
            "t.yaml: e_step is 'guess'; expected 'viterbi' or 'posterior'");
  EXPECT_EQ(read_refusal("demo_labels: ignore"),
            "t.yaml: demo_labels is 'ignore'; expected 'use' or 'check'");
  EXPECT_EQ(read_refusal("airl_reward: exp"),
            "t.yaml: airl_reward is 'exp'; expected 'logit', 'd', 'softplus' "
            "or 'f'");
  EXPECT_NE(read_refusal("airl_log_pi: clipped")
                .find("airl_log_pi is 'clipped'; expected 'sampled' or "
                      "'executed'"),
            std::string::npos);
  EXPECT_NE(read_refusal("discriminator_gate: g")
                .find("discriminator_gate is 'g'; expected 'd' or 'd_and_f'"),
            std::string::npos);
  // A task's section is read the same way.
  EXPECT_NE(read_refusal("hopper:\n  e_step: guess").find("e_step is 'guess'"),
            std::string::npos);
  const TrainerConfig c = read_trainer_config(Config::from_string(
      "e_step: posterior\ndemo_labels: check\nairl_reward: softplus\n"
      "airl_log_pi: executed\ndiscriminator_gate: d_and_f\n"
      "ppo:\n  lr_schedule: constant"));
  EXPECT_EQ(c.e_step, EStep::kPosterior);
  EXPECT_EQ(c.demo_labels, DemoLabels::kCheck);
  EXPECT_EQ(c.airl_reward, AirlRewardForm::kSoftplus);
  EXPECT_EQ(c.airl_log_pi, AirlLogPi::kExecuted);
  EXPECT_EQ(c.discriminator_gate, DiscriminatorGate::kDAndF);
  EXPECT_EQ(c.ppo.lr_schedule, LrSchedule::kConstant);
  const std::string yaml = trainer_config_to_yaml(c);
  for (const char* line :
       {"e_step: \"posterior\"", "demo_labels: \"check\"",
        "airl_reward: \"softplus\"", "airl_log_pi: \"executed\"",
        "discriminator_gate: \"d_and_f\"", "lr_schedule: \"constant\""}) {
    EXPECT_NE(yaml.find(line), std::string::npos) << line << "\n" << yaml;
  }
  const TrainerConfig again =
      read_trainer_config(Config::from_string(yaml, "written"));
  EXPECT_EQ(trainer_config_to_yaml(again), yaml);
}

TEST(TrainerConfig, RefusesBadValuesNamingThem) {
  TrainerConfig c;
  c.algo = "hairll";
  EXPECT_NE(refusal(c).find("hairll"), std::string::npos);
  EXPECT_NE(refusal(c).find("option_gail"), std::string::npos);
  c = TrainerConfig();
  c.airl_option_temperature = -1;
  EXPECT_NE(refusal(c).find("airl_option_temperature"), std::string::npos);
  c = TrainerConfig();
  c.argmax_option_envs = c.ppo.envs;  // the high level would learn nothing
  EXPECT_NE(refusal(c).find("argmax_option_envs is 8"), std::string::npos);
  c = TrainerConfig();
  c.algo = "hbc";  // BC has no rollouts to train the posterior on
  c.e_step = EStep::kPosterior;
  EXPECT_NE(refusal(c).find("use e_step 'viterbi'"), std::string::npos);
  // A learned reward is for ppo and option_ppo (which the trainer refuses
  // without one: a config file may leave it to the command line).
  c = TrainerConfig();
  c.algo = "option_ppo";
  EXPECT_EQ(refusal(c), "");
  c.reward = "run/reward.pt";
  EXPECT_EQ(refusal(c), "");
  c.algo = "hairl";
  EXPECT_NE(refusal(c).find("learns its own reward from demos"),
            std::string::npos);
  c = TrainerConfig();
  c.reward_potential = true;
  EXPECT_NE(refusal(c).find("reward_potential is for algo ppo or option_ppo"),
            std::string::npos);
  c.algo = "option_ppo";
  EXPECT_EQ(refusal(c), "");
  // The shaped f is AIRL's alone.
  c = TrainerConfig();
  c.discriminator.shaped = true;
  for (const char* algo : {"hairl", "option_airl", "airl"}) {
    c.algo = algo;
    EXPECT_EQ(refusal(c), "") << algo;
  }
  for (const char* algo : {"gail", "hgail", "hbc", "ppo"}) {
    c.algo = algo;
    EXPECT_NE(refusal(c).find("discriminator.shaped is AIRL's shaped f"),
              std::string::npos)
        << algo;
  }
  EXPECT_EQ(
      read_trainer_config(Config::from_string("airl_reward: f")).airl_reward,
      AirlRewardForm::kF);
  c = TrainerConfig();
  c.final_episodes = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  EXPECT_THROW(read_trainer_config(Config::from_string("itrations: 3")),
               std::invalid_argument);
  // threads: auto or a positive count, the message naming what came.
  EXPECT_TRUE(read_trainer_config(Config::from_string("threads: auto"))
                  .threads.is_auto());
  EXPECT_EQ(
      read_trainer_config(Config::from_string("threads: 3")).threads.count, 3);
  for (const char* bad : {"threads: 0", "threads: many", "threads: 2.5"}) {
    try {
      read_trainer_config(Config::from_string(bad));
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("expected auto or a positive"),
                std::string::npos)
          << e.what();
    }
  }
  // The YAML written into checkpoints reads back to the same config.
  TrainerConfig custom = tiny_config("hgail");
  custom.threads.count = 3;
  const TrainerConfig again =
      read_trainer_config(Config::from_string(trainer_config_to_yaml(custom)));
  EXPECT_EQ(trainer_config_to_yaml(again), trainer_config_to_yaml(custom));
}

// One set of defaults: a TrainerConfig{} (what library users and the tests
// start from) is the configuration the package ships.
TEST(TrainerConfig, DefaultsAreTheShippedConfig) {
  const std::string shipped = HAIRL_MODEL_DIR "/../config/hairl.yaml";
  EXPECT_EQ(
      trainer_config_to_yaml(TrainerConfig()),
      trainer_config_to_yaml(read_trainer_config(Config::from_file(shipped))));
}

// A section named after a task overrides the settings for that task only,
// whether the task comes from the file or from the caller.
TEST(TrainerConfig, ATaskSectionOverridesForThatTaskOnly) {
  const Config file = Config::from_string(
      "task: hopper\nbc_lr: 0.01\nppo:\n  epochs: 4\n"
      "walker2d:\n  bc_lr: 0.02\n  ppo:\n    epochs: 6\n");
  const TrainerConfig hopper = read_trainer_config(file);
  EXPECT_EQ(hopper.task, "hopper");
  EXPECT_DOUBLE_EQ(hopper.bc_lr, 0.01);
  EXPECT_EQ(hopper.ppo.epochs, 4);
  const TrainerConfig walker = read_trainer_config(file, "walker2d");
  EXPECT_EQ(walker.task, "walker2d");
  EXPECT_DOUBLE_EQ(walker.bc_lr, 0.02);
  EXPECT_EQ(walker.ppo.epochs, 6);
  EXPECT_EQ(walker.bc_minibatch, hopper.bc_minibatch);
  EXPECT_DOUBLE_EQ(
      read_trainer_config(Config::from_string("task: walker2d\n"
                                              "walker2d: {bc_lr: 0.03}\n"))
          .bc_lr,
      0.03);
  const std::string shipped = HAIRL_MODEL_DIR "/../config/hairl.yaml";
  EXPECT_FALSE(read_trainer_config(Config::from_file(shipped), "walker2d")
                   .bc_pretrain_fits_std);
  // config/hairl_shaped.yaml starts from reward_source.yaml, which starts
  // from hairl.yaml: every file's task sections apply.
  const std::string shaped_file =
      HAIRL_MODEL_DIR "/../config/hairl_shaped.yaml";
  const TrainerConfig shaped =
      read_trainer_config(Config::from_file(shaped_file), "walker2d");
  EXPECT_TRUE(shaped.discriminator.shaped);
  EXPECT_FALSE(shaped.bc_pretrain_fits_std);
  const int warm_start_epochs =
      read_trainer_config(Config::from_file(shipped), "hopper")
          .bc_pretrain_epochs;
  EXPECT_GT(warm_start_epochs, 0);
  EXPECT_EQ(shaped.bc_pretrain_epochs, warm_start_epochs);
  const TrainerConfig shaped_hopper =
      read_trainer_config(Config::from_file(shaped_file), "hopper");
  EXPECT_TRUE(shaped_hopper.discriminator.state_only);
  EXPECT_EQ(shaped_hopper.bc_pretrain_epochs, 0);  // reward_source.yaml's
  // The disabled ant takes antgoal's section (a YAML alias).
  EXPECT_TRUE(
      read_trainer_config(Config::from_file(shipped), "antgoal_disabled")
          .absorbing);
  // Unknown keys in a section, and a section that would change the task,
  // are refused by name.
  const auto message = [](const std::string& yaml) {
    try {
      read_trainer_config(Config::from_string(yaml), "walker2d");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("walker2d: {bc_lrr: 0.1}\n").find("bc_lrr"),
            std::string::npos);
  EXPECT_NE(message("walker2d: {task: hopper}\n").find("task"),
            std::string::npos);
  EXPECT_NE(message("walker: {bc_lr: 0.1}\n").find("walker"),
            std::string::npos);
}

}  // namespace
}  // namespace hairl
