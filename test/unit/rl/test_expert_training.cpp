// Expert training: PPO on a task's true reward, stopped and resumed.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "../../metrics_rows.h"
#include "../nn/policy_fixtures.h"
#include "../test_helpers.h"
#include "hairl/io/checkpoint.h"
#include "hairl/rl/expert_training.h"

namespace hairl {
namespace {

TEST(ExpertTraining, AStoppedRunResumesBitForBit) {
  ExpertConfig config;
  config.task = "patrol";
  config.seed = 4;
  config.eval_every = 2;
  config.eval_episodes = 2;
  config.policy = test::small_flat_policy();
  config.ppo.envs = 2;
  config.ppo.steps = 64;
  config.ppo.minibatch = 32;
  config.ppo.epochs = 2;
  config.total_steps = 6 * 128;
  const std::string straight = testing::TempDir() + "/expert_straight";
  const std::string stopped = testing::TempDir() + "/expert_stopped";
  std::filesystem::remove_all(straight);
  std::filesystem::remove_all(stopped);
  const ExpertResult result =
      train_expert(config, HAIRL_MODEL_DIR, straight, nullptr);
  // result.yaml reports the best checkpoint on fresh episodes.
  const std::string yaml = test::read_text(straight + "/result.yaml");
  EXPECT_NE(yaml.find("checkpoint: " + straight + "/expert.pt"),
            std::string::npos)
      << yaml;
  std::ostringstream mean;
  mean.precision(10);
  mean << "eval_mean: " << result.final_eval.mean() << "\n";
  EXPECT_NE(yaml.find(mean.str()), std::string::npos) << yaml;
  // Stopped after its evaluation at iteration 4 (the progress callback
  // runs after state.pt is written), then run again to the end; the
  // default generator is disturbed in between, as another run would.
  try {
    train_expert(config, HAIRL_MODEL_DIR, stopped, [](const ExpertProgress& p) {
      if (p.iteration == 4) throw std::runtime_error("stop");
    });
    FAIL();
  } catch (const std::runtime_error&) {
  }
  torch::randn({100});
  train_expert(config, HAIRL_MODEL_DIR, stopped, nullptr);
  EXPECT_EQ(test::metrics_without_times(straight),
            test::metrics_without_times(stopped));
  const PolicyCheckpoint a = load_policy(straight + "/last.pt");
  const PolicyCheckpoint b = load_policy(stopped + "/last.pt");
  const auto pa = a.policy->parameters(), pb = b.policy->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(pa[i].equal(pb[i]));
  // Another run's state is refused by name.
  config.seed = 5;
  try {
    train_expert(config, HAIRL_MODEL_DIR, stopped, nullptr);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "holds a run of another configuration ('seed: 4', not "
                  "'seed: 5')"),
              std::string::npos)
        << e.what();
  }
  // Another thread count is the same run.
  config.seed = 4;
  config.threads.count = 2;
  EXPECT_NO_THROW(train_expert(config, HAIRL_MODEL_DIR, stopped, nullptr));
  // The composed expert's kind is not trained.
  config.policy.kind = PolicyKind::kAntPushExpert;
  EXPECT_THROW(train_expert(config, HAIRL_MODEL_DIR, stopped, nullptr),
               std::invalid_argument);
}

}  // namespace
}  // namespace hairl
