// rostest probe of rollout workers: a train.launch run whose rollout slices
// went to two rollout_worker nodes equals hairl_train's in-process run of
// the same configuration, row for row; so does one during which a worker is
// SIGKILLed and another joins, and one during which a worker stalls
// (SIGSTOP) past the trainer's worker_timeout.
#include <gtest/gtest.h>
#include <hairl/Train.h>
#include <hairl/TrainProgress.h>
#include <rosgraph_msgs/Log.h>
#include <std_msgs/UInt64.h>

#include <atomic>
#include <fstream>
#include <map>

#include "../command.h"
#include "../metrics_rows.h"
#include "ros_test_helpers.h"

namespace {

using hairl::test::metrics_without_times;
using hairl::test::run_command;
using hairl::test::wait_for;

std::string root, demos, config;

// The in-process run's rows, made once per folder.
std::string in_process(const std::string& run, int iterations) {
  static std::map<std::string, std::string> made;
  if (made.count(run)) return made[run];
  const hairl::test::CommandResult r = run_command(
      std::string(HAIRL_TRAIN_TOOL) + " " + config + " " + run + " --demos " +
      demos + " --iterations " + std::to_string(iterations) + " 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
  return made[run] = metrics_without_times(run);
}

bool run_done(const std::string& run) {
  std::ifstream result(run + "/result.yaml");
  return result.good();
}

uint64_t jobs_of(const std::string& worker) {
  ros::NodeHandle nh;
  std::atomic<uint64_t> jobs{0};
  std::atomic<bool> got{false};
  ros::Subscriber sub = nh.subscribe<std_msgs::UInt64>(
      worker + "/jobs", 1, [&](const std_msgs::UInt64::ConstPtr& m) {
        jobs = m->data;
        got = true;
      });
  wait_for([&] { return got.load(); }, 10.0);
  return jobs;
}

TEST(RolloutWorkers, ARunOnWorkersEqualsTheInProcessRun) {
  const std::string run = root + "/with_workers";
  ASSERT_TRUE(wait_for([&] { return run_done(run); }, 200.0));
  // Four slices a rollout, four rollouts: every slice went to a worker.
  EXPECT_EQ(jobs_of("/rollout_worker_1") + jobs_of("/rollout_worker_2"), 16u);
  const std::string expected = in_process(root + "/in_process", 4);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(metrics_without_times(run), expected);
}

// Starts a 30-iteration run of the trainer node into `run`.
void start_run(const std::string& run) {
  ASSERT_TRUE(wait_for([&] { return run_done(root + "/with_workers"); }, 200));
  hairl::Train srv;
  srv.request.output = run;
  srv.request.iterations = 30;
  srv.request.seed = -1;
  srv.request.demos = {demos};
  ASSERT_TRUE(ros::service::call("/trainer_node/train", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
}

TEST(RolloutWorkers, AKilledWorkersSlicesRunInTheTrainerAndANewOneJoins) {
  const std::string run = root + "/killed_worker";
  ASSERT_NO_FATAL_FAILURE(start_run(run));
  const uint64_t before = jobs_of("/rollout_worker_2");
  ASSERT_TRUE(
      wait_for([&] { return jobs_of("/rollout_worker_2") > before; }, 60.0));
  run_command("pkill -9 -f '__name:=rollout_worker_[2]'");
  run_command(
      "bash -c 'rosrun hairl rollout_worker __name:=late_worker "
      "> /dev/null 2>&1 &'");
  ASSERT_TRUE(wait_for([&] { return run_done(run); }, 200.0));
  const uint64_t late = jobs_of("/late_worker");
  run_command("pkill -f '__name:=late_worke[r]'");
  EXPECT_GT(late, 0u);
  EXPECT_EQ(metrics_without_times(run),
            in_process(root + "/in_process_30", 30));
}

// (The patterns' brackets keep pkill from matching its own shell; the
// quotes keep the shell from globbing them.)
// worker_timeout is 10 s in workers.test: the stalled worker's round waits
// that long, then its slices run in the trainer and it gets no more.
TEST(RolloutWorkers, AStalledWorkersSlicesRunInTheTrainerAfterTheTimeout) {
  ros::NodeHandle nh;
  std::atomic<bool> warned{false};
  ros::Subscriber rosout = nh.subscribe<rosgraph_msgs::Log>(
      "/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& log) {
        if (log->msg.find("rollout_worker_1") != std::string::npos &&
            log->msg.find("took longer than 10.0 s") != std::string::npos)
          warned = true;
      });
  const std::string run = root + "/stalled_worker";
  ASSERT_NO_FATAL_FAILURE(start_run(run));
  const uint64_t before = jobs_of("/rollout_worker_1");
  ASSERT_TRUE(
      wait_for([&] { return jobs_of("/rollout_worker_1") > before; }, 60.0));
  run_command("pkill -STOP -f '__name:=rollout_worker_[1]'");
  const bool done = wait_for([&] { return run_done(run); }, 200.0);
  run_command("pkill -CONT -f '__name:=rollout_worker_[1]'");
  ASSERT_TRUE(done);
  EXPECT_TRUE(warned) << "no timeout warning for rollout_worker_1";
  EXPECT_EQ(metrics_without_times(run),
            in_process(root + "/in_process_30", 30));
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_rollout_workers");
  ros::NodeHandle pnh("~");
  root = pnh.param<std::string>("root", "");
  demos = pnh.param<std::string>("demos", "");
  config = pnh.param<std::string>("config", "");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
