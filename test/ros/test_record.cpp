// rostest probe of recording: 3 episodes of the shipped expert land in a
// closed bag that reads back with the actions the policy published.
#include <gtest/gtest.h>
#include <hairl/Action.h>
#include <hairl/RecordDemos.h>
#include <hairl/RecordProgress.h>
#include <sys/stat.h>
#include <unistd.h>

#include <mutex>
#include <set>

#include "../command.h"
#include "hairl/ros/demo_bag.h"
#include "ros_test_helpers.h"

namespace {

using hairl::test::wait_for;

bool exists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

TEST(Record, ThreeEpisodesReadBackWithThePublishedActions) {
  ros::NodeHandle nh, pnh("~");
  const std::string bag = pnh.param<std::string>("bag", "");
  ASSERT_FALSE(bag.empty());
  std::mutex mutex;
  std::set<std::vector<double>> published;
  ros::Subscriber sub = nh.subscribe<hairl::Action>(
      "action", 1000, [&](const hairl::Action::ConstPtr& a) {
        std::lock_guard<std::mutex> lock(mutex);
        published.insert(a->action);
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  // The recorder renames BAG.active to BAG when it has closed it.
  ASSERT_TRUE(wait_for([&] { return exists(bag); }, 90.0)) << bag;
  EXPECT_FALSE(exists(bag + ".active"));
  ros::WallDuration(0.5).sleep();

  hairl::DemoLoadReport report;
  const hairl::Demonstrations demos =
      hairl::load_demo_bags({bag}, "hopper", &report);
  ASSERT_EQ(demos.episodes.size(), 3u);
  EXPECT_EQ(demos.observation_size, 11);
  EXPECT_EQ(demos.action_size, 3);
  EXPECT_FALSE(demos.annotated());  // a flat expert reports no options
  std::lock_guard<std::mutex> lock(mutex);
  size_t matched = 0, total = 0;
  for (const auto& e : demos.episodes) {
    EXPECT_GT(e.length(), 100);
    EXPECT_GT(e.total_reward(), 300.0);
    for (int t = 0; t < e.length(); ++t) {
      const Eigen::RowVectorXd row = e.actions.row(t);
      matched += published.count(
          std::vector<double>(row.data(), row.data() + row.size()));
      ++total;
    }
  }
  // The probe may have missed the first actions before it connected.
  EXPECT_GT(matched, total * 9 / 10);
  std::remove(bag.c_str());
}

TEST(Record, TrainerRecordsDemosOnRequestAndRefusesASecondRecording) {
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::service::waitForService("/trainer_node/record_demos",
                                           ros::Duration(30)));
  std::mutex mutex;
  std::vector<hairl::RecordProgress> progress;
  ros::Subscriber sub = nh.subscribe<hairl::RecordProgress>(
      "/trainer_node/record_progress", 100,
      [&](const hairl::RecordProgress::ConstPtr& p) {
        std::lock_guard<std::mutex> lock(mutex);
        progress.push_back(*p);
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ASSERT_TRUE(wait_for([&] { return sub.getNumPublishers() > 0; }));
  // The publisher takes the connection a moment after the probe sees it.
  ros::WallDuration(1.0).sleep();
  const std::string bag = ::testing::TempDir() + "hairl_service_" +
                          std::to_string(::getpid()) + ".bag";
  hairl::RecordDemos request;
  request.request.bag = bag;
  request.request.episodes = 2;
  request.request.source = "test";
  ASSERT_TRUE(ros::service::call("/trainer_node/record_demos", request));
  ASSERT_TRUE(request.response.success) << request.response.message;
  hairl::RecordDemos second = request;
  ASSERT_TRUE(ros::service::call("/trainer_node/record_demos", second));
  EXPECT_FALSE(second.response.success);
  EXPECT_NE(second.response.message.find("is running"), std::string::npos);

  ASSERT_TRUE(wait_for(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return !progress.empty() && progress.back().done;
      },
      60.0));
  {
    // One message per finished episode, then the done one. On a loaded
    // machine the first can still go out before the publisher has taken the
    // probe's connection, so only the last episode's is required.
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_GE(progress.size(), 2u);
    EXPECT_EQ(progress.back().episodes, 2u);
    const hairl::RecordProgress& last_episode = progress[progress.size() - 2];
    EXPECT_FALSE(last_episode.done);
    EXPECT_EQ(last_episode.episodes, 2u);
    EXPECT_LE(progress.size(), 3u);
  }
  const hairl::Demonstrations demos = hairl::load_demo_bags({bag}, "hopper");
  EXPECT_EQ(demos.episodes.size(), 2u);
  std::remove(bag.c_str());
}

TEST(Record, CtrlCMidEpisodeKeepsEveryFinishedEpisode) {
  const std::string bag = ::testing::TempDir() + "hairl_ctrlc_" +
                          std::to_string(::getpid()) + ".bag";
  // An unbounded recording interrupted by Ctrl-C once it has logged its
  // second episode (within 60 s), not after a fixed time, which a loaded
  // machine may not fill. rosrun execs the node, so $! is the recorder.
  const std::string log = bag + ".log";
  const std::string command =
      "rosrun hairl demo_recorder __name:=ctrlc_recorder _bag:=" + bag +
      " _episodes:=0 > " + log +
      " 2>&1 & pid=$!; for i in $(seq 600); do "
      "grep -q ' 2 so far' " +
      log +
      " && break; sleep 0.1; done; "
      "kill -INT $pid; wait $pid; cat " +
      log + "; rm -f " + log;
  const std::string text = hairl::test::run_command(command).output;
  ASSERT_TRUE(exists(bag)) << text;
  EXPECT_FALSE(exists(bag + ".active"));
  EXPECT_NE(text.find("whole episode(s)"), std::string::npos) << text;
  hairl::DemoLoadReport report;
  const hairl::Demonstrations demos =
      hairl::load_demo_bags({bag}, "hopper", &report);
  EXPECT_GE(demos.episodes.size(), 2u);
  EXPECT_LE(report.incomplete_dropped, 1);  // the one Ctrl-C cut short
  std::remove(bag.c_str());
}

// A simulator restarted mid-recording starts its clock and its episode ids
// again; the bag keeps its runs' episodes apart. Its own simulator, expert
// and recorder in a namespace: kill the simulator after the second episode,
// start another, stop after the fourth.
TEST(Record, ASimulatorRestartMidRecordingKeepsEveryEpisodeApart) {
  const std::string ns = "restart_" + std::to_string(::getpid());
  const std::string bag = ::testing::TempDir() + "hairl_" + ns + ".bag";
  const std::string log = bag + ".log";
  const std::string wait_for_episodes =
      "for i in $(seq 1200); do grep -q ' %d so far' " + log +
      " && break; sleep 0.1; done; ";
  auto waiting = [&](int n) {
    std::string w = wait_for_episodes;
    w.replace(w.find("%d"), 2, std::to_string(n));
    return w;
  };
  const std::string sim =
      "rosrun hairl sim_node _task:=hopper _mode:=lockstep > /dev/null 2>&1 "
      "& sim=$!; ";
  const std::string command =
      "export ROSCONSOLE_STDOUT_LINE_BUFFERED=1 ROS_NAMESPACE=" + ns + "; " +
      sim +
      "rosrun hairl policy_node _task:=hopper _checkpoint:=$(rospack find "
      "hairl)/data/experts/hopper.pt _deterministic:=true > /dev/null 2>&1 "
      "& policy=$!; sleep 1; "
      "rosrun hairl demo_recorder _bag:=" +
      bag + " _episodes:=0 _sim:=/" + ns + "/sim_node > " + log +
      " 2>&1 & recorder=$!; " + waiting(2) + "kill -INT $sim; wait $sim; " +
      sim + waiting(4) +
      "kill -INT $recorder; wait $recorder; kill -INT $sim $policy; "
      "wait; cat " +
      log + "; rm -f " + log;
  const std::string text = hairl::test::run_command(command).output;
  ASSERT_TRUE(exists(bag)) << text;
  ASSERT_NE(text.find(" 4 so far"), std::string::npos) << text;
  // Every episode the recorder counted, none merged: the two runs' episodes
  // 1 and 2 stay four episodes, each a whole 1,000-step expert episode.
  const size_t counted = text.rfind(" so far");
  const int recorded = std::stoi(text.substr(text.rfind(',', counted) + 2));
  hairl::DemoLoadReport report;
  const hairl::Demonstrations demos =
      hairl::load_demo_bags({bag}, "hopper", &report);
  EXPECT_EQ(static_cast<int>(demos.episodes.size()), recorded) << text;
  for (const auto& episode : demos.episodes) {
    EXPECT_EQ(episode.length(), 1000) << episode.source;
  }
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_NE(report.warnings[0].find("spans 2 simulator runs"),
            std::string::npos)
      << report.warnings[0];
  std::remove(bag.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return hairl::test::run_all_tests(argc, argv, "test_record");
}
