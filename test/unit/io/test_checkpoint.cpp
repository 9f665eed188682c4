// Checkpoints: round trip, and a clear error for every kind of bad file.
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "hairl/core/config.h"
#include "hairl/io/checked_file.h"
#include "hairl/io/checkpoint.h"

namespace hairl {
namespace {

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        ::testing::TempDir() + "hairl_checkpoint_" + std::to_string(::getpid());
    ::mkdir(dir_.c_str(), 0755);
    torch::manual_seed(0);
    config_.options = 3;
    config_.embedding = 6;
    config_.actor_hidden = {8};
    config_.critic_hidden = {8};
    policy_ = make_policy(4, 2, config_);
    policy_->update_normalizer(torch::randn({50, 4}) * 2 + 1);
    path_ = dir_ + "/policy.pt";
    save_policy(path_, "hopper", *policy_, 1234);
  }
  std::string bytes() const {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void write(const std::string& path, const std::string& data) const {
    std::ofstream(path, std::ios::binary) << data;
  }
  std::string load_error(const std::string& path) const {
    try {
      load_policy(path);
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "(no error)";
  }
  std::string dir_, path_;
  PolicyConfig config_;
  Policy policy_;
};

TEST_F(CheckpointTest, RoundTripKeepsEverything) {
  const PolicyCheckpoint loaded = load_policy(path_);
  EXPECT_EQ(loaded.task, "hopper");
  EXPECT_EQ(loaded.training_steps, 1234u);
  EXPECT_EQ(loaded.policy->num_options(), 3);
  const torch::Tensor obs = torch::randn({5, 4});
  const torch::Tensor prev = torch::tensor({0, 1, 2, 3, 3}, torch::kLong);
  const PolicyAction a =
      act(*policy_, policy_->normalize(obs), prev, ActMode::kDeterministic);
  const PolicyAction b = act(*loaded.policy, loaded.policy->normalize(obs),
                             prev, ActMode::kDeterministic);
  EXPECT_TRUE(a.action.equal(b.action));
  EXPECT_TRUE(a.option_probs.equal(b.option_probs));
  EXPECT_NO_THROW(check_compatible(loaded, path_, "hopper", 4, 2));
}

TEST_F(CheckpointTest, WrongTaskOrSizesAreNamed) {
  const PolicyCheckpoint loaded = load_policy(path_);
  try {
    check_compatible(loaded, path_, "walker2d", 17, 6);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "is for hopper (4 observations, 2 actions); "
                  "expected walker2d (17 observations, 6 actions)"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(CheckpointTest, MissingTruncatedCorruptAndForeignFilesAreRefused) {
  EXPECT_NE(load_error(dir_ + "/none.pt").find("does not exist"),
            std::string::npos);
  // A folder given as a checkpoint is named as one.
  EXPECT_NE(load_error(dir_).find("is a directory; expected a policy "
                                  "checkpoint file"),
            std::string::npos)
      << load_error(dir_);
  const std::string good = bytes();
  write(dir_ + "/truncated.pt", good.substr(0, good.size() / 2));
  EXPECT_NE(load_error(dir_ + "/truncated.pt").find("is truncated"),
            std::string::npos);
  write(dir_ + "/empty.pt", "");
  EXPECT_NE(
      load_error(dir_ + "/empty.pt").find("not a hairl policy checkpoint"),
      std::string::npos);
  write(dir_ + "/text.pt", "hello, not a checkpoint\n");
  EXPECT_NE(load_error(dir_ + "/text.pt").find("not a hairl policy checkpoint"),
            std::string::npos);
  // A flipped byte anywhere in the payload fails the checksum.
  for (size_t at = 40; at < good.size(); at += good.size() / 13) {
    std::string damaged = good;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x5a);
    write(dir_ + "/flipped.pt", damaged);
    EXPECT_NE(load_error(dir_ + "/flipped.pt").find("is corrupt"),
              std::string::npos)
        << "byte " << at;
  }
  // A torch archive of its own, without hairl's header.
  torch::serialize::OutputArchive other;
  other.write("weights", torch::ones({3}));
  other.save_to(dir_ + "/other.pt");
  EXPECT_NE(
      load_error(dir_ + "/other.pt").find("not a hairl policy checkpoint"),
      std::string::npos);
}

TEST_F(CheckpointTest, UnknownVersionAndMismatchedWeightsAreRefused) {
  auto rewrite = [&](const std::string& name, uint32_t version,
                     const std::string& yaml) {
    torch::serialize::OutputArchive archive;
    archive.write("task", c10::IValue(std::string("hopper")));
    archive.write("observation_size", c10::IValue(int64_t{4}));
    archive.write("action_size", c10::IValue(int64_t{2}));
    archive.write("policy_config", c10::IValue(yaml));
    archive.write("training_steps", c10::IValue(int64_t{0}));
    torch::serialize::OutputArchive weights;
    policy_->save(weights);
    archive.write("policy", weights);
    std::ostringstream payload;
    archive.save_to(payload);
    write_checked_file(dir_ + "/" + name, "policy", version, payload.str());
    return dir_ + "/" + name;
  };
  PolicyConfig wider = config_;
  wider.actor_hidden = {9};
  EXPECT_NE(load_error(rewrite("v99.pt", 99, config_to_yaml(config_)))
                .find("format version 99; this hairl reads version 1"),
            std::string::npos);
  EXPECT_NE(load_error(rewrite("wider.pt", 1, config_to_yaml(wider)))
                .find("weights do not match"),
            std::string::npos);
  EXPECT_NE(load_error(rewrite("badcfg.pt", 1, "kind: tree\n"))
                .find("invalid network configuration"),
            std::string::npos);
}

TEST_F(CheckpointTest, AFailedWriteLeavesTheOldFile) {
  const std::string before = bytes();
  EXPECT_THROW(write_atomically(path_,
                                [](const std::string& tmp) {
                                  std::ofstream(tmp) << "partial";
                                  throw std::runtime_error("disk full");
                                }),
               std::runtime_error);
  EXPECT_EQ(bytes(), before);
  EXPECT_THROW(save_policy("/nonexistent/dir/p.pt", "hopper", *policy_, 0),
               CheckpointError);
  // Text files (a run's config.yaml, result.yaml) likewise.
  const std::string text = dir_ + "/result.yaml";
  write_file_atomically(text, "final_mean: 1\n");
  std::ifstream in(text);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}),
            "final_mean: 1\n");
  EXPECT_THROW(write_file_atomically("/nonexistent/dir/result.yaml", "x\n"),
               CheckpointError);
}

}  // namespace
}  // namespace hairl
