// rostest probe of a running sim_node (see sim_node.test and
// sim_node_realtime.test): services, topics, tf, bad input.
#include <gtest/gtest.h>
#include <hairl/Action.h>
#include <hairl/GetInfo.h>
#include <hairl/Observation.h>
#include <hairl/Reset.h>
#include <hairl/Step.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/SetBool.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <mutex>
#include <tuple>
#include <utility>

#include "../command.h"
#include "hairl/core/option_colours.h"
#include "ros_test_helpers.h"

namespace {

using hairl::test::wait_for;

const std::string kSim = "/sim_node";

hairl::Action action_of(std::vector<double> values) {
  hairl::Action a;
  a.action = std::move(values);
  a.option = -1;
  return a;
}

// Keeps the latest message of a topic.
template <typename Msg>
struct Latest {
  Latest(ros::NodeHandle& nh, const std::string& topic) {
    sub =
        nh.subscribe<Msg>(topic, 100, [this](const typename Msg::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex);
          msg = m;
          ++count;
        });
  }
  typename Msg::ConstPtr get() {
    std::lock_guard<std::mutex> lock(mutex);
    return msg;
  }
  std::mutex mutex;
  typename Msg::ConstPtr msg;
  std::atomic<int> count{0};
  ros::Subscriber sub;
};

class SimNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(
        ros::service::waitForService(kSim + "/get_info", ros::Duration(20)));
  }
  ros::NodeHandle nh;
};

using Lockstep = SimNodeTest;
using Realtime = SimNodeTest;
using AntPushSim = SimNodeTest;
using SimTimeLockstep = SimNodeTest;

TEST_F(Lockstep, InfoDescribesTheHopper) {
  hairl::GetInfo info;
  ASSERT_TRUE(ros::service::call(kSim + "/get_info", info));
  EXPECT_EQ(info.response.task, "hopper");
  EXPECT_EQ(info.response.observation_dim, 11u);
  EXPECT_EQ(info.response.action_dim, 3u);
  EXPECT_EQ(info.response.joint_names,
            (std::vector<std::string>{"rootx", "rootz", "rooty", "thigh_joint",
                                      "leg_joint", "foot_joint"}));
  EXPECT_EQ(info.response.actuator_names.size(), 3u);
  EXPECT_NEAR(info.response.dt, 0.008, 1e-12);
  EXPECT_EQ(info.response.horizon, 1000u);
  EXPECT_EQ(info.response.mode, "lockstep");
  EXPECT_EQ(info.response.action_low, (std::vector<double>{-1, -1, -1}));
}

TEST_F(Lockstep, ResetThenStepThroughTheService) {
  hairl::Reset reset;
  reset.request.use_seed = true;
  reset.request.seed = 4;
  ASSERT_TRUE(ros::service::call(kSim + "/reset", reset));
  ASSERT_TRUE(reset.response.success);
  const hairl::Observation first = reset.response.observation;
  EXPECT_EQ(first.step, 0u);
  EXPECT_EQ(first.observation.size(), 11u);
  EXPECT_NEAR(first.observation[0], 1.25, 0.01);  // torso height

  hairl::Step step;
  step.request.action = action_of({0.1, 0.2, -0.3});
  ASSERT_TRUE(ros::service::call(kSim + "/step", step));
  ASSERT_TRUE(step.response.success) << step.response.message;
  EXPECT_EQ(step.response.observation.step, 1u);
  EXPECT_EQ(step.response.observation.episode, first.episode);
  EXPECT_EQ(step.response.observation.observation.size(), 11u);
  EXPECT_GT(step.response.observation.header.stamp, first.header.stamp);
  EXPECT_NEAR(step.response.observation.episode_time, 0.008, 1e-12);

  // The same seed gives the same first observation.
  hairl::Reset again = reset;
  ASSERT_TRUE(ros::service::call(kSim + "/reset", again));
  EXPECT_EQ(again.response.observation.observation, first.observation);
  EXPECT_EQ(again.response.observation.episode, first.episode + 1);
}

TEST_F(Lockstep, BadActionsAreRefusedAndTheNodeStillSteps) {
  hairl::Reset reset;
  ASSERT_TRUE(ros::service::call(kSim + "/reset", reset));
  hairl::Step wrong_length;
  wrong_length.request.action = action_of({0.1, 0.2});
  ASSERT_TRUE(ros::service::call(kSim + "/step", wrong_length));
  EXPECT_FALSE(wrong_length.response.success);
  EXPECT_NE(wrong_length.response.message.find("expects 3"), std::string::npos)
      << wrong_length.response.message;
  // The refusal answers with the current observation, not a zeroed one.
  EXPECT_EQ(wrong_length.response.observation.episode,
            reset.response.observation.episode);
  EXPECT_GE(wrong_length.response.observation.episode, 1u);
  EXPECT_EQ(wrong_length.response.observation.header.stamp,
            reset.response.observation.header.stamp);
  EXPECT_EQ(wrong_length.response.observation.observation,
            reset.response.observation.observation);

  hairl::Step nan_action;
  nan_action.request.action = action_of({0.1, std::nan(""), 0.0});
  ASSERT_TRUE(ros::service::call(kSim + "/step", nan_action));
  EXPECT_FALSE(nan_action.response.success);
  EXPECT_NE(nan_action.response.message.find("action[1]"), std::string::npos)
      << nan_action.response.message;

  // Bad actions on the topic are refused too; the episode did not move.
  ros::Publisher pub = nh.advertise<hairl::Action>("action", 10);
  ASSERT_TRUE(wait_for([&] { return pub.getNumSubscribers() > 0; }));
  pub.publish(action_of({1, 2, 3, 4}));

  hairl::Step good;
  good.request.action = action_of({0, 0, 0});
  ASSERT_TRUE(ros::service::call(kSim + "/step", good));
  EXPECT_TRUE(good.response.success) << good.response.message;
  EXPECT_EQ(good.response.observation.step, 1u);
}

TEST_F(Lockstep, TopicsCarryObservationsJointStatesAndTf) {
  Latest<hairl::Observation> observation(nh, "observation");
  Latest<sensor_msgs::JointState> joints(nh, "joint_states");
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener listener(tf_buffer);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  // The observation topic is latched: a new subscriber gets the current one.
  ASSERT_TRUE(wait_for([&] { return observation.count > 0; }));
  ros::Publisher pub = nh.advertise<hairl::Action>("action", 10);
  ASSERT_TRUE(wait_for([&] {
    return pub.getNumSubscribers() > 0 && joints.sub.getNumPublishers() > 0;
  }));

  // Lockstep over topics: each action gives the next observation.
  for (int k = 0; k < 5; ++k) {
    const auto before = observation.get();
    pub.publish(action_of({0.0, 0.0, 0.0}));
    // By stamp: the node repeats an unanswered observation (resend_timeout).
    ASSERT_TRUE(wait_for([&] {
      return observation.get()->header.stamp != before->header.stamp;
    }));
    const auto after = observation.get();
    EXPECT_EQ(after->observation.size(), 11u);
    if (!after->terminated && !after->truncated && after->step > 0) {
      EXPECT_EQ(after->step, before->step + 1);
    }
  }
  // An action stamped for an older observation is dropped; one stamped for
  // the current observation applies.
  const auto current = observation.get();
  hairl::Action stale = action_of({0.0, 0.0, 0.0});
  stale.header.stamp = current->header.stamp - ros::Duration(0.008);
  pub.publish(stale);
  hairl::Action fresh = action_of({0.0, 0.0, 0.0});
  fresh.header = current->header;
  pub.publish(fresh);
  ASSERT_TRUE(wait_for([&] {
    return observation.get()->header.stamp != current->header.stamp;
  }));
  ros::WallDuration(0.2)
      .sleep();  // time for the stale one to apply, were it to
  const auto next = observation.get();
  EXPECT_EQ(next->header.stamp, current->header.stamp + ros::Duration(0.008));

  ASSERT_TRUE(wait_for([&] { return joints.count > 0; }));
  const auto js = joints.get();
  EXPECT_EQ(js->name.size(), 6u);
  EXPECT_EQ(js->position.size(), 6u);
  EXPECT_EQ(js->velocity.size(), 6u);
  EXPECT_EQ(js->effort.size(), 6u);

  ASSERT_TRUE(wait_for(
      [&] { return tf_buffer.canTransform("world", "torso", ros::Time(0)); }));
  const auto torso = tf_buffer.lookupTransform("world", "torso", ros::Time(0));
  EXPECT_NEAR(torso.transform.translation.z, 1.25, 0.1);
  EXPECT_TRUE(tf_buffer.canTransform("world", "foot", ros::Time(0)));
}

// RViz's view: every geom (Hopper: the floor and four capsules, each a
// cylinder and two caps), the robot in the colour of the option of the
// action it runs, that option's name, and a `robot` frame to follow.
TEST_F(Lockstep, SceneMarkersShowTheRobotInItsOptionsColour) {
  Latest<visualization_msgs::MarkerArray> markers(nh, "scene_markers");
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener listener(tf_buffer);
  ros::Publisher actions = nh.advertise<hairl::Action>("action", 10);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ASSERT_TRUE(wait_for([&] { return markers.sub.getNumPublishers() > 0; }));
  hairl::Action a = action_of({0.0, 0.0, 0.0});
  a.option = 2;
  auto says_option_2 = [&] {
    const auto m = markers.get();
    return m && !m->markers.empty() && m->markers.back().text == "option 2";
  };
  ASSERT_TRUE(wait_for([&] {
    actions.publish(a);
    return says_option_2();
  }));
  const auto m = markers.get();
  ASSERT_EQ(m->markers.size(), 14u);  // 13 parts and the text
  const hairl::Colour c = hairl::option_colour(2);
  EXPECT_EQ(m->markers[0].ns, "geoms");
  EXPECT_EQ(m->markers[0].header.frame_id, "world");
  EXPECT_NE(m->markers[0].color.g, c.g);  // the floor keeps its colour
  for (size_t i = 1; i < 13; ++i) {
    EXPECT_FLOAT_EQ(m->markers[i].color.g, c.g) << i;
    EXPECT_FLOAT_EQ(m->markers[i].color.r, c.r) << i;
  }
  ASSERT_TRUE(wait_for([&] {
    return tf_buffer.canTransform("world", "robot", ros::Time(0)) &&
           tf_buffer.canTransform("world", "torso", ros::Time(0));
  }));
  const auto robot = tf_buffer.lookupTransform("world", "robot", ros::Time(0));
  const auto torso = tf_buffer.lookupTransform("world", "torso", ros::Time(0));
  EXPECT_NEAR(robot.transform.translation.z, torso.transform.translation.z,
              0.2);
  EXPECT_DOUBLE_EQ(robot.transform.rotation.w, 1.0);
}

TEST_F(Lockstep, AnUnansweredObservationIsRepeated) {
  std::mutex mutex;
  std::vector<hairl::Observation> seen;
  ros::Subscriber sub = nh.subscribe<hairl::Observation>(
      "observation", 100, [&](const hairl::Observation::ConstPtr& o) {
        std::lock_guard<std::mutex> lock(mutex);
        seen.push_back(*o);
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  // resend_timeout is 0.5 s: 1.6 s without an action gives repeats.
  ros::WallDuration(1.6).sleep();
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_GE(seen.size(), 3u);
  for (const auto& o : seen) {
    EXPECT_EQ(o.header.stamp, seen.front().header.stamp);
    EXPECT_EQ(o.step, seen.front().step);
    EXPECT_EQ(o.observation, seen.front().observation);
  }
}

TEST_F(Lockstep, PauseRefusesSteps) {
  std_srvs::SetBool pause;
  pause.request.data = true;
  ASSERT_TRUE(ros::service::call(kSim + "/pause", pause));
  hairl::Step step;
  step.request.action = action_of({0, 0, 0});
  ASSERT_TRUE(ros::service::call(kSim + "/step", step));
  EXPECT_FALSE(step.response.success);
  EXPECT_NE(step.response.message.find("paused"), std::string::npos);
  pause.request.data = false;
  ASSERT_TRUE(ros::service::call(kSim + "/pause", pause));
  ASSERT_TRUE(ros::service::call(kSim + "/step", step));
  EXPECT_TRUE(step.response.success) << step.response.message;
}

TEST_F(Lockstep, EpisodesRestartAutomaticallyAfterTheEnd) {
  hairl::Reset reset;
  ASSERT_TRUE(ros::service::call(kSim + "/reset", reset));
  ros::ServiceClient step = nh.serviceClient<hairl::Step>(kSim + "/step", true);
  hairl::Step srv;
  srv.request.action = action_of({1, 1, 1});  // falls over quickly
  for (int t = 0; t < 1000; ++t) {
    ASSERT_TRUE(step.call(srv));
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    if (srv.response.observation.terminated) break;
  }
  ASSERT_TRUE(srv.response.observation.terminated);
  const uint64_t ended = srv.response.observation.episode;
  ASSERT_TRUE(step.call(srv));
  EXPECT_EQ(srv.response.observation.episode, ended + 1);
  EXPECT_EQ(srv.response.observation.step, 1u);
}

// Runs a second sim_node with `args`; returns its exit status and output.
// Each run has a node name of its own: private parameters set with _name:=
// stay on the parameter server after the node exits.
std::pair<int, std::string> run_sim_node(const std::string& args) {
  static int runs = 0;
  const std::string command = "rosrun hairl sim_node __name:=bad_sim_" +
                              std::to_string(++runs) + " " + args + " 2>&1";
  const hairl::test::CommandResult result = hairl::test::run_command(command);
  return {result.status, result.output};
}

TEST_F(Lockstep, WatchEpisodesRefusesBadParametersAndHelps) {
  hairl::test::CommandResult run = hairl::test::run_command(
      "rosrun hairl watch_episodes __name:=watch_bad _episodes:=abc 2>&1");
  EXPECT_EQ(WEXITSTATUS(run.status), 2) << run.output;
  EXPECT_NE(
      run.output.find("/watch_bad/episodes is 'abc'; expected an integer"),
      std::string::npos)
      << run.output;
  run = hairl::test::run_command(
      "rosrun hairl watch_episodes __name:=watch_zero _episodes:=0 2>&1");
  EXPECT_EQ(WEXITSTATUS(run.status), 2) << run.output;
  run = hairl::test::run_command("rosrun hairl watch_episodes --help 2>&1");
  EXPECT_EQ(WEXITSTATUS(run.status), 0) << run.output;
  EXPECT_NE(run.output.find("usage: rosrun hairl watch_episodes"),
            std::string::npos)
      << run.output;
}

TEST_F(Lockstep, BadModelPathFailsAtStartWithMujocosError) {
  const auto [status, text] = run_sim_node("_model:=/nonexistent/robot.xml");
  EXPECT_NE(status, 0);
  EXPECT_NE(text.find("cannot load MuJoCo model '/nonexistent/robot.xml'"),
            std::string::npos)
      << text;
}

TEST_F(Lockstep, UnknownParameterValuesFailAtStartNamingThem) {
  auto [status, text] = run_sim_node("_mode:=fast");
  EXPECT_NE(status, 0);
  EXPECT_NE(text.find("~mode is 'fast'; expected 'lockstep' or 'realtime'"),
            std::string::npos)
      << text;
  std::tie(status, text) = run_sim_node("_task:=cheetah");
  EXPECT_NE(status, 0);
  EXPECT_NE(text.find("unknown task 'cheetah'"), std::string::npos) << text;
  std::tie(status, text) = run_sim_node("_real_time_factor:=-2.0");
  EXPECT_NE(status, 0);
  EXPECT_NE(text.find("~real_time_factor is -2"), std::string::npos) << text;
  // A value of the wrong type is refused, not replaced by the default.
  std::tie(status, text) = run_sim_node("_seed:=abc");
  EXPECT_NE(status, 0);
  EXPECT_NE(text.find("/seed is 'abc'; expected an integer"), std::string::npos)
      << text;
  std::tie(status, text) = run_sim_node("_publish_tf:=maybe");
  EXPECT_NE(status, 0);
  EXPECT_NE(text.find("/publish_tf is 'maybe'; expected true or false"),
            std::string::npos)
      << text;
}

TEST_F(Realtime, StepsOnItsOwnAndPublishesAMonotonicClock) {
  Latest<hairl::Observation> observation(nh, "observation");
  std::mutex mutex;
  std::vector<ros::Time> clocks;
  ros::Subscriber clock_sub = nh.subscribe<rosgraph_msgs::Clock>(
      "/clock", 1000, [&](const rosgraph_msgs::Clock::ConstPtr& c) {
        std::lock_guard<std::mutex> lock(mutex);
        clocks.push_back(c->clock);
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  // Unbounded real-time factor: thousands of steps, and episodes ending and
  // restarting on their own under zero torque.
  ASSERT_TRUE(wait_for([&] { return observation.count > 2000; }, 30.0));
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_GT(clocks.size(), 100u);
    for (size_t i = 1; i < clocks.size(); ++i) {
      ASSERT_GT(clocks[i], clocks[i - 1]) << "clock went back at " << i;
    }
  }
  const auto latest = observation.get();
  EXPECT_GT(latest->episode, 1u);

  hairl::Step step;
  step.request.action = action_of({0, 0, 0});
  ASSERT_TRUE(ros::service::call(kSim + "/step", step));
  EXPECT_FALSE(step.response.success);
  EXPECT_NE(step.response.message.find("realtime"), std::string::npos);

  hairl::GetInfo info;
  ASSERT_TRUE(ros::service::call(kSim + "/get_info", info));
  EXPECT_EQ(info.response.mode, "realtime");
}

TEST_F(Realtime, TheHeldActionIsZeroAfterAnAutomaticReset) {
  Latest<hairl::Observation> observation(nh, "observation");
  Latest<sensor_msgs::JointState> joints(nh, "joint_states");
  // At an unbounded rate an episode lasts milliseconds: watch every message.
  std::atomic<double> largest_effort{0.0};
  ros::Subscriber efforts = nh.subscribe<sensor_msgs::JointState>(
      "joint_states", 10000, [&](const sensor_msgs::JointState::ConstPtr& m) {
        for (double e : m->effort) {
          if (std::abs(e) > largest_effort) largest_effort = std::abs(e);
        }
      });
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::Publisher pub = nh.advertise<hairl::Action>("action", 10);
  ASSERT_TRUE(wait_for([&] {
    return pub.getNumSubscribers() > 0 && observation.count > 0 &&
           efforts.getNumPublishers() > 0;
  }));
  // One action, held until the episode ends (full torque topples the
  // hopper), then never again.
  pub.publish(action_of({1.0, -1.0, 1.0}));
  ASSERT_TRUE(wait_for([&] { return largest_effort > 1.0; }));
  const uint64_t episode = observation.get()->episode;
  ASSERT_TRUE(
      wait_for([&] { return observation.get()->episode > episode + 2; }, 30.0));
  for (double effort : joints.get()->effort) EXPECT_EQ(effort, 0.0);
}

TEST_F(SimTimeLockstep, ABadActionRightAfterStartIsLogged) {
  // Under /use_sim_time the clock stands still until a step: a throttle in
  // ROS time would swallow this warning.
  std::atomic<bool> warned{false};
  ros::Subscriber rosout = nh.subscribe<rosgraph_msgs::Log>(
      "/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& log) {
        if (log->level == rosgraph_msgs::Log::WARN &&
            log->msg.find("action refused") != std::string::npos) {
          warned = true;
        }
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ros::Publisher pub = nh.advertise<hairl::Action>("action", 10);
  ASSERT_TRUE(wait_for([&] {
    return pub.getNumSubscribers() > 0 && rosout.getNumPublishers() > 0;
  }));
  // /rosout counts the test's own publisher too, so sim_node's link may come
  // up after the first refusal: refuse again until one warning arrives (a
  // throttle in ROS time would swallow every one of them).
  ros::WallTime last_sent;
  EXPECT_TRUE(wait_for(
      [&] {
        if ((ros::WallTime::now() - last_sent).toSec() > 0.3) {
          pub.publish(action_of({0.1, 0.2}));
          last_sent = ros::WallTime::now();
        }
        return warned.load();
      },
      10.0));
}

}  // namespace

int main(int argc, char** argv) {
  return hairl::test::run_all_tests(argc, argv, "test_sim_node");
}

namespace {

TEST_F(AntPushSim, PublishesTheBlocksJointsAndFrame) {
  hairl::GetInfo info;
  ASSERT_TRUE(ros::service::call(kSim + "/get_info", info));
  EXPECT_EQ(info.response.task, "antpush");
  EXPECT_EQ(info.response.observation_dim, 107u);
  Latest<sensor_msgs::JointState> joints(nh, "joint_states");
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener listener(tf_buffer);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ASSERT_TRUE(wait_for([&] { return joints.count > 0; }));
  const auto js = joints.get();
  // The torso's free joint as MoveIt's seven variables, eight hinges and
  // the block's two slide joints: the whole qpos.
  ASSERT_EQ(js->name.size(), 17u);
  EXPECT_EQ(js->name[0], "root/trans_x");
  EXPECT_EQ(js->name[6], "root/rot_w");
  EXPECT_NEAR(js->position[6], 1.0, 0.2);  // the ant starts upright
  EXPECT_EQ(js->name[15], "movable_x_2_2");
  EXPECT_EQ(js->name[16], "movable_y_2_2");
  ASSERT_TRUE(wait_for([&] {
    return tf_buffer.canTransform("world", "movable_2_2", ros::Time(0));
  }));
  const auto block =
      tf_buffer.lookupTransform("world", "movable_2_2", ros::Time(0));
  EXPECT_NEAR(block.transform.translation.y, 8.0, 0.5);
  EXPECT_NEAR(block.transform.translation.z, 2.0, 0.1);
}

}  // namespace
