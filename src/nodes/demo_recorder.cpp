// demo_recorder: records demonstrations (observation, action, joint_states,
// /clock and one demo_info) into a bag, for ~episodes whole episodes or
// until stopped. The bag is written as PATH.active and renamed to PATH when
// closed, also on Ctrl-C, so every finished episode is kept; the reader
// drops the unfinished one. All bag writing lives in hairl::DemoBagWriter.
#include <hairl/GetInfo.h>
#include <ros/ros.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <set>

#include "hairl/ros/demo_bag.h"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

class Recorder {
 public:
  Recorder(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    std::string path;
    if (!pnh.getParam("bag", path) || path.empty()) {
      throw std::invalid_argument(
          "~bag is not set; expected the bag path to write");
    }
    pnh.param("episodes", episodes_wanted_, 0);
    if (episodes_wanted_ < 0) {
      throw std::invalid_argument("~episodes is " +
                                  std::to_string(episodes_wanted_) +
                                  "; expected >= 0 (0 records until stopped)");
    }
    const std::string sim = pnh.param<std::string>("sim", "/sim_node");
    if (!ros::service::waitForService(sim + "/get_info", ros::Duration(30))) {
      throw std::runtime_error("no " + sim + "/get_info service after 30 s");
    }
    hairl::GetInfo info;
    if (!ros::service::call(sim + "/get_info", info)) {
      throw std::runtime_error(sim + "/get_info failed");
    }
    writer_ = std::make_unique<hairl::DemoBagWriter>(path);
    hairl::DemoInfo demo;
    demo.header.stamp = ros::Time::now();
    demo.task = info.response.task;
    demo.observation_dim = info.response.observation_dim;
    demo.action_dim = info.response.action_dim;
    demo.dt = info.response.dt;
    demo.source = pnh.param<std::string>("source", "");
    writer_->write(receive_time(), demo);

    const auto hints = ros::TransportHints().tcpNoDelay();
    observation_sub_ = nh.subscribe("observation", 1000,
                                    &Recorder::on_observation, this, hints);
    action_sub_ =
        nh.subscribe("action", 1000, &Recorder::on_action, this, hints);
    joint_sub_ =
        nh.subscribe("joint_states", 1000, &Recorder::on_joints, this, hints);
    clock_sub_ = nh.subscribe("/clock", 1000, &Recorder::on_clock, this, hints);
    ROS_INFO("demo_recorder: recording %s demonstrations to %s (%s)",
             demo.task.c_str(), path.c_str(),
             episodes_wanted_
                 ? (std::to_string(episodes_wanted_) + " episodes").c_str()
                 : "until stopped");
  }

  bool done() const {
    return episodes_wanted_ > 0 && finished_ >= episodes_wanted_;
  }

  void close() {
    writer_->close();
    std::printf("demo_recorder: %d whole episode(s), %llu steps in %s\n",
                finished_, static_cast<unsigned long long>(steps_),
                writer_->path().c_str());
    std::fflush(stdout);
  }

 private:
  // Bag times are receive times, so that the order of actions and
  // observations is kept for controllers that do not stamp their actions.
  static ros::Time receive_time() {
    const ros::WallTime now = ros::WallTime::now();
    return ros::Time(now.sec, now.nsec);
  }

  void on_observation(const hairl::Observation::ConstPtr& msg) {
    if (done()) return;
    writer_->write(receive_time(), *msg);
    if (msg->step == 0) started_.insert(msg->episode);
    if ((msg->terminated || msg->truncated) && started_.count(msg->episode)) {
      started_.erase(msg->episode);
      ++finished_;
      steps_ += msg->step;
      ROS_INFO("demo_recorder: episode %llu recorded (%u steps), %d so far",
               static_cast<unsigned long long>(msg->episode), msg->step,
               finished_);
    }
  }
  void on_action(const hairl::Action::ConstPtr& msg) {
    if (!done()) writer_->write(receive_time(), *msg);
  }
  void on_joints(const sensor_msgs::JointState::ConstPtr& msg) {
    if (!done()) writer_->write(receive_time(), *msg);
  }
  void on_clock(const rosgraph_msgs::Clock::ConstPtr& msg) {
    if (!done()) writer_->write(receive_time(), *msg);
  }

  std::unique_ptr<hairl::DemoBagWriter> writer_;
  int episodes_wanted_ = 0;
  int finished_ = 0;
  uint64_t steps_ = 0;
  std::set<uint64_t> started_;  // episodes seen from their first step
  ros::Subscriber observation_sub_, action_sub_, joint_sub_, clock_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "demo_recorder", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<Recorder> recorder;
  try {
    recorder = std::make_unique<Recorder>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("demo_recorder cannot start: %s", e.what());
    return 1;
  }
  while (!g_stop && !recorder->done() && ros::ok()) {
    ros::spinOnce();
    ros::WallDuration(0.001).sleep();
  }
  try {
    recorder->close();
  } catch (const std::exception& e) {
    ROS_FATAL("demo_recorder: %s", e.what());
    return 1;
  }
  ros::shutdown();
  return 0;
}
