// rostest probe of deploy.launch: the shipped expert runs episodes, options
// lock, checkpoints hot-swap, and bad requests are refused while it acts.
#include <gtest/gtest.h>
#include <hairl/Action.h>
#include <hairl/LoadCheckpoint.h>
#include <hairl/Observation.h>
#include <hairl/OptionSwitch.h>
#include <hairl/SetOption.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <functional>
#include <mutex>

#include "hairl/io/checkpoint.h"
#include "ros_test_helpers.h"

namespace {

using hairl::test::wait_for;

const std::string kPolicy = "/policy_node";

class Deploy : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ros::service::waitForService(kPolicy + "/set_option",
                                             ros::Duration(30)));
    obs_sub_ = nh_.subscribe<hairl::Observation>(
        "observation", 1000, [this](const hairl::Observation::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          observations_.push_back(*m);
        });
    action_sub_ = nh_.subscribe<hairl::Action>(
        "action", 1000, [this](const hairl::Action::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          actions_.push_back(*m);
        });
    switch_sub_ = nh_.subscribe<hairl::OptionSwitch>(
        kPolicy + "/option", 100,
        [this](const hairl::OptionSwitch::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          switches_.push_back(*m);
        });
    spinner_.start();
    dir_ = ::testing::TempDir() + "hairl_deploy_" + std::to_string(::getpid());
    ::mkdir(dir_.c_str(), 0755);
  }
  void TearDown() override { spinner_.stop(); }

  size_t action_count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return actions_.size();
  }
  // A hierarchical policy for Hopper with random weights.
  std::string option_checkpoint(const std::string& task, int obs, int act) {
    hairl::PolicyConfig config;
    config.options = 4;
    const std::string path = dir_ + "/" + task + "_options.pt";
    hairl::save_policy(path, task, *hairl::make_policy(obs, act, config), 0);
    return path;
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{1};
  ros::Subscriber obs_sub_, action_sub_, switch_sub_;
  std::mutex mutex_;
  std::vector<hairl::Observation> observations_;
  std::vector<hairl::Action> actions_;
  std::vector<hairl::OptionSwitch> switches_;
  std::string dir_;
};

TEST_F(Deploy, TheShippedExpertRunsWholeEpisodes) {
  // Episodes end (the expert lives to the 1000-step limit or falls) and the
  // next starts; every action answers its observation.
  ASSERT_TRUE(wait_for(
      [&] {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const auto& o : observations_) {
          if (o.terminated || o.truncated) return true;
        }
        return false;
      },
      60.0));
  // ~option shows each episode start, even for a flat policy.
  ASSERT_TRUE(wait_for(
      [&] {
        std::lock_guard<std::mutex> guard(mutex_);
        return !switches_.empty();
      },
      30.0));
  std::lock_guard<std::mutex> lock(mutex_);
  ASSERT_GT(actions_.size(), 100u);
  for (const auto& a : actions_) {
    ASSERT_EQ(a.action.size(), 3u);
    EXPECT_EQ(a.option, -1);  // a flat expert has no options to report
    EXPECT_TRUE(a.option_probabilities.empty());
  }
  // The flat policy's one option, 0, at an episode's first step.
  EXPECT_EQ(switches_.back().option, 0);
  EXPECT_EQ(switches_.back().previous, -1);
  EXPECT_EQ(switches_.back().step, 0u);
  // The action stamped for an observation carries that observation's stamp.
  bool matched = false;
  for (const auto& o : observations_) {
    for (const auto& a : actions_) matched |= a.header.stamp == o.header.stamp;
  }
  EXPECT_TRUE(matched);
}

TEST_F(Deploy, HotSwapLocksOptionsAndRefusesBadRequestsWhileActing) {
  hairl::LoadCheckpoint load;
  load.request.path = option_checkpoint("hopper", 11, 3);
  ASSERT_TRUE(ros::service::call(kPolicy + "/load_checkpoint", load));
  ASSERT_TRUE(load.response.success) << load.response.message;

  hairl::SetOption lock;
  lock.request.option = 2;
  ASSERT_TRUE(ros::service::call(kPolicy + "/set_option", lock));
  ASSERT_TRUE(lock.response.success) << lock.response.message;
  const size_t mark = action_count();
  ASSERT_TRUE(wait_for([&] { return action_count() > mark + 50; }));
  {
    std::lock_guard<std::mutex> guard(mutex_);
    for (size_t i = mark + 5; i < actions_.size(); ++i) {
      ASSERT_EQ(actions_[i].option, 2) << "action " << i;
      ASSERT_EQ(actions_[i].option_probabilities.size(), 4u);
    }
  }
  // The switch to the locked option reaches a watcher of ~option.
  EXPECT_TRUE(wait_for([&] {
    std::lock_guard<std::mutex> guard(mutex_);
    return !switches_.empty() && switches_.back().option == 2 &&
           switches_.back().locked;
  }));

  hairl::SetOption out_of_range;
  out_of_range.request.option = 7;
  ASSERT_TRUE(ros::service::call(kPolicy + "/set_option", out_of_range));
  EXPECT_FALSE(out_of_range.response.success);
  EXPECT_NE(out_of_range.response.message.find("out of range"),
            std::string::npos)
      << out_of_range.response.message;

  std::ofstream(dir_ + "/garbage.pt") << "not a checkpoint";
  hairl::LoadCheckpoint bad;
  bad.request.path = dir_ + "/garbage.pt";
  ASSERT_TRUE(ros::service::call(kPolicy + "/load_checkpoint", bad));
  EXPECT_FALSE(bad.response.success);
  EXPECT_NE(bad.response.message.find("previous policy keeps running"),
            std::string::npos);
  hairl::LoadCheckpoint other_task;
  other_task.request.path = option_checkpoint("walker2d", 17, 6);
  ASSERT_TRUE(ros::service::call(kPolicy + "/load_checkpoint", other_task));
  EXPECT_FALSE(other_task.response.success);
  EXPECT_NE(other_task.response.message.find("is for walker2d"),
            std::string::npos)
      << other_task.response.message;

  // Still acting, with the policy that was loaded and the lock kept.
  const size_t after = action_count();
  ASSERT_TRUE(wait_for([&] { return action_count() > after + 50; }));
  {
    std::lock_guard<std::mutex> guard(mutex_);
    EXPECT_EQ(actions_.back().option, 2);
  }
  // Swapping to a flat policy releases the lock, says so, and ~option
  // (latched) stops reporting it.
  hairl::LoadCheckpoint flat;
  flat.request.path =
      ros::package::getPath("hairl") + "/data/experts/hopper.pt";
  ASSERT_TRUE(ros::service::call(kPolicy + "/load_checkpoint", flat));
  ASSERT_TRUE(flat.response.success) << flat.response.message;
  EXPECT_NE(flat.response.message.find("the lock on option 2 is released"),
            std::string::npos)
      << flat.response.message;
  EXPECT_TRUE(wait_for([&] {
    std::lock_guard<std::mutex> guard(mutex_);
    return !switches_.empty() && !switches_.back().locked &&
           switches_.back().option == -1;
  }));
  hairl::SetOption release;
  release.request.option = -1;
  ASSERT_TRUE(ros::service::call(kPolicy + "/set_option", release));
  EXPECT_TRUE(release.response.success);
  std_srvs::SetBool stochastic;
  stochastic.request.data = false;
  ASSERT_TRUE(ros::service::call(kPolicy + "/set_deterministic", stochastic));
  EXPECT_TRUE(stochastic.response.success);
}

}  // namespace

int main(int argc, char** argv) {
  return hairl::test::run_all_tests(argc, argv, "test_policy_node");
}
