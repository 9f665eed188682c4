// rostest probe of trainer_node: a tiny train.launch run publishes its
// progress and leaves its files; ~evaluate answers on the result; a second
// ~train is refused while one runs; ~stop saves; a run whose process was
// killed resumes from its saved iteration; a run trains on another's
// learned reward.
#include <gtest/gtest.h>
#include <hairl/Evaluate.h>
#include <hairl/Train.h>
#include <hairl/TrainProgress.h>
#include <std_srvs/Trigger.h>
#include <sys/stat.h>

#include <atomic>
#include <fstream>
#include <mutex>
#include <vector>

#include "../command.h"
#include "hairl/ros/demo_bag.h"
#include "hairl/ros/params.h"
#include "ros_test_helpers.h"

namespace {

using hairl::test::wait_for;

bool exists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

class Progress {
 public:
  Progress() {
    ros::NodeHandle nh;
    sub_ = nh.subscribe<hairl::TrainProgress>(
        "/trainer_node/progress", 1000,
        [this](const hairl::TrainProgress::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          messages_.push_back(*m);
        });
  }
  std::vector<hairl::TrainProgress> of(const std::string& run) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<hairl::TrainProgress> out;
    for (const auto& m : messages_) {
      if (m.run_id == run) out.push_back(m);
    }
    return out;
  }
  bool done(const std::string& run) {
    for (const auto& m : of(run)) {
      if (m.done) return true;
    }
    return false;
  }

 private:
  std::mutex mutex_;
  std::vector<hairl::TrainProgress> messages_;
  ros::Subscriber sub_;
};

Progress* progress = nullptr;
std::string root, demos, config;

hairl::Train::Response train(const std::string& output, bool resume,
                             int iterations = 0) {
  hairl::Train srv;
  srv.request.output = output;
  srv.request.resume = resume;
  srv.request.iterations = iterations;
  srv.request.seed = -1;
  srv.request.demos = {demos};
  EXPECT_TRUE(ros::service::call("/trainer_node/train", srv));
  return srv.response;
}

// What every node reads its parameters with.
TEST(Params, TakeTheirTypeOrTheFallbackAndNameAWrongValue) {
  ros::NodeHandle pnh("~params_probe");
  EXPECT_EQ(hairl::param(pnh, "unset", 7), 7);
  pnh.setParam("count", 3);
  pnh.setParam("word", std::string("abc"));
  EXPECT_EQ(hairl::param(pnh, "count", 0), 3);
  EXPECT_DOUBLE_EQ(hairl::param(pnh, "count", 0.5), 3.0);       // int as double
  EXPECT_EQ(hairl::param<std::string>(pnh, "count", ""), "3");  // a folder
  try {
    hairl::param(pnh, "word", 0);
    ADD_FAILURE() << "a string was taken as an integer";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "params_probe/word is 'abc'; expected an integer"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(hairl::param(pnh, "count", false), std::invalid_argument);
}

TEST(TrainerNode, TheLaunchedRunPublishesProgressAndLeavesItsFiles) {
  const std::string run = root + "/first";
  ASSERT_TRUE(wait_for([&] { return progress->done(run); }, 200.0));
  const auto messages = progress->of(run);
  ASSERT_GE(messages.size(), 4u);  // 4 iterations, then done
  EXPECT_EQ(messages.back().iteration, 4);
  EXPECT_TRUE(messages.back().success) << messages.back().message;
  EXPECT_NE(messages.back().message.find("policy.pt"), std::string::npos);
  // The final report names the final policy's video.
  EXPECT_NE(messages.back().message.find("video      " + run + "/final.mp4"),
            std::string::npos)
      << messages.back().message;
  EXPECT_GT(messages.front().env_steps, 0u);
  for (const char* file :
       {"/policy.pt", "/best.pt", "/state.pt", "/metrics.csv", "/curve.png",
        "/result.yaml", "/final.mp4"}) {
    EXPECT_TRUE(exists(run + file)) << run + file;
  }
  std::ifstream csv(run + "/metrics.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 5);  // header and 4 iterations
}

TEST(TrainerNode, EvaluatesTheRunsPolicyAndRecordsABag) {
  ASSERT_TRUE(wait_for([&] { return progress->done(root + "/first"); }, 200.0));
  hairl::Evaluate srv;
  srv.request.episodes = 2;
  srv.request.deterministic = true;
  srv.request.seed = 3;
  srv.request.bag = root + "/evaluation.bag";
  ASSERT_TRUE(ros::service::call("/trainer_node/evaluate", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  ASSERT_EQ(srv.response.returns.size(), 2u);
  EXPECT_GT(srv.response.lengths[0], 0);
  EXPECT_LE(srv.response.min, srv.response.mean);
  const hairl::Demonstrations recorded =
      hairl::load_demo_bags({srv.request.bag}, "hopper");
  ASSERT_EQ(recorded.episodes.size(), 2u);
  EXPECT_EQ(recorded.episodes[0].length(), srv.response.lengths[0]);
  EXPECT_NEAR(recorded.episodes[0].total_reward(), srv.response.returns[0],
              1e-6);
  // And filmed: both episodes from their resets, every third step.
  srv.request.bag = "";
  srv.request.video = root + "/evaluation.mp4";
  ASSERT_TRUE(ros::service::call("/trainer_node/evaluate", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_NE(srv.response.message.find("video " + srv.request.video),
            std::string::npos);
  const auto probe = hairl::test::run_command(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=width,height,nb_read_frames -of csv=p=0 " +
      srv.request.video);
  const int skip = 3;  // Hopper's 125 steps a second, filmed at 41.7
  EXPECT_EQ(probe.output,
            "640,480," +
                std::to_string((srv.response.lengths[0] + skip) / skip +
                               (srv.response.lengths[1] + skip) / skip) +
                "\n");
  srv.request.video = "";
  // Options sampled with mean actions: the message names the mode.
  srv.request.sample_options = true;
  srv.request.bag = "";
  ASSERT_TRUE(ros::service::call("/trainer_node/evaluate", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_NE(srv.response.message.find("sampled_options"), std::string::npos)
      << srv.response.message;
  srv.request.sample_options = false;
  // A damaged checkpoint gets a message naming it, and the node lives on.
  const std::string bad = root + "/bad.pt";
  std::ofstream(bad) << "not a checkpoint";
  srv.request.checkpoint = bad;
  srv.request.bag = "";
  ASSERT_TRUE(ros::service::call("/trainer_node/evaluate", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find(bad), std::string::npos);
  // So does an episode count past what runs side by side (uint32's largest
  // would turn negative as an int).
  srv.request.checkpoint = "";
  srv.request.episodes = 4294967295u;
  ASSERT_TRUE(ros::service::call("/trainer_node/evaluate", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(
      srv.response.message.find("episodes is 4294967295; expected 1 to 10000"),
      std::string::npos)
      << srv.response.message;
}

TEST(TrainerNode, RefusesASecondRunAndStopsAfterSaving) {
  ASSERT_TRUE(wait_for([&] { return progress->done(root + "/first"); }, 200.0));
  const std::string run = root + "/long";
  const hairl::Train::Response first = train(run, false, 500);
  ASSERT_TRUE(first.success) << first.message;
  EXPECT_EQ(first.run_id, run);
  const hairl::Train::Response second = train(root + "/other", false, 500);
  EXPECT_FALSE(second.success);
  EXPECT_NE(second.message.find("a run is going"), std::string::npos)
      << second.message;
  const hairl::Train::Response negative = train(root + "/other", false, -5);
  EXPECT_FALSE(negative.success);
  EXPECT_NE(negative.message.find("iterations -5"), std::string::npos)
      << negative.message;
  ASSERT_TRUE(wait_for([&] { return progress->of(run).size() >= 2; }, 60.0));
  std_srvs::Trigger stop;
  ASSERT_TRUE(ros::service::call("/trainer_node/stop", stop));
  EXPECT_TRUE(stop.response.success);
  ASSERT_TRUE(wait_for([&] { return progress->done(run); }, 60.0));
  const hairl::TrainProgress last = progress->of(run).back();
  EXPECT_TRUE(last.success) << last.message;
  EXPECT_LT(last.iteration, 500);
  EXPECT_NE(last.message.find("stopped"), std::string::npos);
  // Both ways to resume, for a service caller and a launch user.
  EXPECT_NE(last.message.find("resume: true"), std::string::npos)
      << last.message;
  EXPECT_NE(last.message.find("train.launch resume:=" + run), std::string::npos)
      << last.message;
  EXPECT_TRUE(exists(run + "/state.pt"));
  // ~progress is latched: a subscriber that comes after the run still gets
  // its last message.
  ros::NodeHandle nh;
  std::atomic<bool> got{false};
  ros::Subscriber late = nh.subscribe<hairl::TrainProgress>(
      "/trainer_node/progress", 1,
      [&](const hairl::TrainProgress::ConstPtr& m) {
        if (m->run_id == run && m->done) got = true;
      });
  EXPECT_TRUE(wait_for([&] { return got.load(); }, 10.0));
}

TEST(TrainerNode, ResumesARunWhoseProcessWasKilled) {
  ASSERT_TRUE(wait_for([&] { return progress->done(root + "/long"); }, 200.0));
  // hairl_train in its own process, SIGKILLed after its first checkpoint.
  const std::string run = root + "/killed";
  const hairl::test::CommandResult killed =
      hairl::test::run_command("bash -c '" HAIRL_TRAIN_TOOL " " + config + " " +
                               run + " --demos " + demos +
                               " --iterations 500 > /dev/null 2>&1 & pid=$!; "
                               "until [ -f " +
                               run +
                               "/state.pt ]; do sleep 0.05; done; sleep 1; "
                               "kill -9 $pid; wait $pid; echo killed'");
  ASSERT_NE(killed.output.find("killed"), std::string::npos) << killed.output;
  const hairl::Train::Response resumed = train(run, true);
  ASSERT_TRUE(resumed.success) << resumed.message;
  const size_t from = resumed.message.find(" at iteration ");
  ASSERT_NE(from, std::string::npos) << resumed.message;
  const int saved = std::stoi(resumed.message.substr(from + 14));
  EXPECT_GE(saved, 2);
  EXPECT_EQ(saved % 2, 0);  // checkpoints every 2 iterations
  ASSERT_TRUE(wait_for([&] { return !progress->of(run).empty(); }, 60.0));
  EXPECT_EQ(progress->of(run).front().iteration, saved + 1);
  std_srvs::Trigger stop;
  ros::service::call("/trainer_node/stop", stop);
  ASSERT_TRUE(wait_for([&] { return progress->done(run); }, 60.0));
}

// ~train's reward: a fresh option policy trained by PPO on the first run's
// learned reward, without demos (the node's ~demos do not apply); a file
// that is not a reward is refused by name and the node goes on.
TEST(TrainerNode, TrainsAFreshPolicyOnALearnedReward) {
  ASSERT_TRUE(
      wait_for([&] { return progress->done(root + "/killed"); }, 200.0));
  const std::string first = root + "/first";
  ASSERT_TRUE(exists(first + "/reward.pt"));
  hairl::Train srv;
  srv.request.algo = "option_ppo";
  srv.request.reward = first + "/policy.pt";
  srv.request.output = root + "/refused";
  srv.request.seed = -1;
  srv.request.iterations = 2;
  ASSERT_TRUE(ros::service::call("/trainer_node/train", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("not a hairl reward"), std::string::npos)
      << srv.response.message;
  const std::string run = root + "/on_reward";
  srv.request.reward = first + "/reward.pt";
  srv.request.output = run;
  ASSERT_TRUE(ros::service::call("/trainer_node/train", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_NE(srv.response.message.find("on the learned reward"),
            std::string::npos)
      << srv.response.message;
  ASSERT_TRUE(wait_for([&] { return progress->done(run); }, 120.0));
  const hairl::TrainProgress last = progress->of(run).back();
  EXPECT_TRUE(last.success) << last.message;
  EXPECT_EQ(last.iteration, 2);
  EXPECT_TRUE(exists(run + "/policy.pt"));
  EXPECT_FALSE(exists(run + "/reward.pt"));  // PPO learns no reward
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_trainer_node");
  ros::NodeHandle pnh("~");
  root = pnh.param<std::string>("root", "");
  demos = pnh.param<std::string>("demos", "");
  config = pnh.param<std::string>("config", "");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  Progress p;
  progress = &p;
  return RUN_ALL_TESTS();
}
