// How a launch ends: a node that finishes what it was asked (a training
// run, a recording) ends its launch without roslaunch's alarm, and a failed
// run ends it saying why (ros/launch_end.h).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "../../command.h"
#include "hairl/ros/launch_end.h"

namespace hairl {
namespace {

// roslaunch LAUNCH ARGS on a master of its own (a free port) with its logs
// in a scratch ROS_HOME, stopped after two minutes; its output and status.
test::CommandResult launch(const std::string& launch, const std::string& args,
                           const std::string& name) {
  const std::string home = testing::TempDir() + "/launch_" + name;
  return test::run_command(
      "port=$(python3 -c 'import socket; s=socket.socket(); "
      "s.bind((\"127.0.0.1\", 0)); print(s.getsockname()[1])'); "
      "rm -rf " +
      home + "; mkdir -p " + home + "; ROS_HOME=" + home +
      " timeout 120 roslaunch -p $port hairl " + launch + " " + args + " 2>&1");
}

// A run that ends as asked ends its launch without roslaunch's red
// "REQUIRED process has died"; the launch exits 0 (not 124: it ended
// before the timeout).
TEST(Launch, ATrainingRunThatEndsAsAskedEndsTheLaunchCleanly) {
  const std::string run = testing::TempDir() + "/launch_train_run";
  test::run_command("rm -rf " + run);
  const test::CommandResult r =
      launch("train.launch",
             "config:=$(rospack find hairl)/test/data/train_tiny.yaml "
             "eval_episodes:=1 output:=" +
                 run,
             "train");
  ASSERT_TRUE(WIFEXITED(r.status)) << r.output;
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
  EXPECT_EQ(r.output.find("REQUIRED process"), std::string::npos) << r.output;
  EXPECT_TRUE(std::ifstream(run + "/result.yaml").good()) << r.output;
}

// A failed run says why and still ends the launch (roslaunch, stopping it,
// does not show its exit status 1).
TEST(Launch, AFailedRunEndsTheLaunchAndSaysWhy) {
  const test::CommandResult r =
      launch("train.launch",
             "config:=$(rospack find hairl)/test/data/train_tiny.yaml "
             "demos:=/nonexistent/demos.bag output:=" +
                 testing::TempDir() + "/launch_failed_run",
             "failed");
  ASSERT_TRUE(WIFEXITED(r.status)) << r.output;
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;  // not the timeout's 124
  EXPECT_NE(r.output.find("/nonexistent/demos.bag"), std::string::npos)
      << r.output;
}

TEST(Launch, ARecordingThatEndsAsAskedEndsTheLaunchCleanly) {
  const std::string bag = testing::TempDir() + "/launch_record.bag";
  std::remove(bag.c_str());
  const test::CommandResult r = launch(
      "record.launch", "episodes:=1 use_sim_time:=false bag:=" + bag, "record");
  ASSERT_TRUE(WIFEXITED(r.status)) << r.output;
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
  EXPECT_EQ(r.output.find("REQUIRED process"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 whole episode(s)"), std::string::npos) << r.output;
  EXPECT_TRUE(std::ifstream(bag).good()) << r.output;
}

// Outside roslaunch (this test's parent is a shell or catkin), nothing is
// signalled.
TEST(Launch, EndLaunchDoesNothingWithoutARoslaunchParent) {
  EXPECT_FALSE(end_launch());
}

}  // namespace
}  // namespace hairl
