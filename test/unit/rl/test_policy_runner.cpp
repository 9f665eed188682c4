// The policy node's logic: a checkpoint's decisions step by step.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cmath>
#include <string>

#include "hairl/io/checkpoint.h"
#include "hairl/rl/policy_runner.h"

namespace hairl {
namespace {

TEST(PolicyRunner, ActsLocksOptionsAndValidatesInput) {
  const std::string dir = ::testing::TempDir() + "hairl_policy_runner_" +
                          std::to_string(::getpid());
  ::mkdir(dir.c_str(), 0755);
  torch::manual_seed(0);
  PolicyConfig config;
  config.options = 3;
  config.embedding = 6;
  config.actor_hidden = {8};
  config.critic_hidden = {8};
  Policy policy = make_policy(4, 2, config);
  const std::string path = dir + "/policy.pt";
  save_policy(path, "hopper", *policy, 1234);

  PolicyRunner runner(path, 3);
  EXPECT_EQ(runner.task(), "hopper");
  EXPECT_EQ(runner.num_options(), 3);
  Eigen::VectorXd obs = Eigen::VectorXd::Ones(4);
  const Decision d = runner.act(obs);
  EXPECT_EQ(d.action.size(), 2);
  EXPECT_EQ(d.option_probs.size(), 3);
  EXPECT_NEAR(d.option_probs.sum(), 1.0, 1e-6);
  runner.lock_option(2);
  EXPECT_EQ(runner.act(obs).option, 2);
  EXPECT_THROW(runner.lock_option(3), std::out_of_range);
  runner.lock_option(-1);
  EXPECT_THROW(runner.act(Eigen::VectorXd::Ones(5)), std::invalid_argument);
  obs[1] = NAN;
  EXPECT_THROW(runner.act(obs), std::invalid_argument);
  // The same seed gives the same stochastic decisions.
  PolicyRunner a(path, 9), b(path, 9);
  a.set_deterministic(false);
  b.set_deterministic(false);
  obs[1] = 0.3;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a.act(obs).action, b.act(obs).action);
  EXPECT_THROW(PolicyRunner(dir + "/none.pt"), CheckpointError);
}

}  // namespace
}  // namespace hairl
