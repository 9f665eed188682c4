// Reward checkpoints: round trip, and a clear error for bad files.
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>

#include "hairl/io/checkpoint.h"
#include "hairl/io/reward_checkpoint.h"

namespace hairl {
namespace {

class RewardCheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "hairl_reward_checkpoint_" +
           std::to_string(::getpid());
    ::mkdir(dir_.c_str(), 0755);
    torch::manual_seed(0);
    DiscriminatorConfig config;
    config.hidden = {8};
    reward_.task = "hopper";
    reward_.algo = "hairl";
    reward_.form = RewardForm::kF;
    reward_.observation_size = 4;
    reward_.action_size = 2;
    reward_.absorbing = true;
    reward_.training_steps = 4096;
    reward_.discriminator = Discriminator(4, 2, 3, config);
    reward_.normalizer = {torch::randn({4}, torch::kDouble),
                          torch::rand({4}, torch::kDouble) + 0.5,
                          torch::full({1}, 99.0, torch::kDouble)};
    path_ = dir_ + "/reward.pt";
    save_reward(path_, reward_);
  }
  std::string bytes() const {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  std::string load_error(const std::string& path) const {
    try {
      load_reward(path);
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "(no error)";
  }
  std::string dir_, path_;
  RewardCheckpoint reward_;
};

TEST_F(RewardCheckpointTest, RoundTripKeepsEverything) {
  RewardCheckpoint loaded = load_reward(path_);
  EXPECT_EQ(loaded.task, "hopper");
  EXPECT_EQ(loaded.algo, "hairl");
  EXPECT_EQ(loaded.form, RewardForm::kF);
  EXPECT_EQ(loaded.observation_size, 4);
  EXPECT_EQ(loaded.action_size, 2);
  EXPECT_EQ(loaded.options(), 3);
  EXPECT_TRUE(loaded.absorbing);
  EXPECT_EQ(loaded.training_steps, 4096u);
  EXPECT_TRUE(loaded.normalizer.mean.equal(reward_.normalizer.mean));
  EXPECT_TRUE(loaded.normalizer.var.equal(reward_.normalizer.var));
  EXPECT_TRUE(loaded.normalizer.count.equal(reward_.normalizer.count));
  const torch::Tensor obs = torch::randn({5, 4});
  const torch::Tensor act = torch::randn({5, 2});
  const torch::Tensor prev = torch::tensor({3, 0, 1, 2, 3}, torch::kLong);
  const torch::Tensor option = torch::tensor({0, 1, 2, 0, 1}, torch::kLong);
  EXPECT_TRUE(
      reward_.discriminator->forward(obs, prev, option, act)
          .equal(loaded.discriminator->forward(obs, prev, option, act)));
  EXPECT_TRUE(reward_.discriminator->absorbing().equal(
      loaded.discriminator->absorbing()));
}

TEST_F(RewardCheckpointTest, DamagedAndForeignFilesAreRefused) {
  EXPECT_NE(load_error(dir_ + "/none.pt").find("does not exist"),
            std::string::npos);
  const std::string good = bytes();
  std::ofstream(dir_ + "/truncated.pt", std::ios::binary)
      << good.substr(0, good.size() / 2);
  EXPECT_NE(load_error(dir_ + "/truncated.pt").find("is truncated"),
            std::string::npos);
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x5a);
  std::ofstream(dir_ + "/flipped.pt", std::ios::binary) << flipped;
  EXPECT_NE(load_error(dir_ + "/flipped.pt").find("is corrupt"),
            std::string::npos);
  // A reward of an unknown task, or with a broken normaliser.
  RewardCheckpoint other = reward_;
  other.task = "cheetah";
  save_reward(dir_ + "/cheetah.pt", other);
  EXPECT_NE(load_error(dir_ + "/cheetah.pt").find("unknown task 'cheetah'"),
            std::string::npos)
      << load_error(dir_ + "/cheetah.pt");
  other = reward_;
  other.normalizer.var = -reward_.normalizer.var;
  save_reward(dir_ + "/negative.pt", other);
  EXPECT_NE(load_error(dir_ + "/negative.pt").find("negative variance"),
            std::string::npos);
  // A policy checkpoint is not a reward, and a reward is not a policy.
  PolicyConfig config;
  config.actor_hidden = {8};
  config.critic_hidden = {8};
  const Policy policy = make_policy(4, 2, config);
  save_policy(dir_ + "/policy.pt", "hopper", *policy, 0);
  EXPECT_NE(load_error(dir_ + "/policy.pt").find("not a hairl reward"),
            std::string::npos)
      << load_error(dir_ + "/policy.pt");
  try {
    load_policy(path_);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("not a hairl policy"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hairl
