#include "hairl/ros/demo_recording.h"

#include <ros/time.h>

namespace hairl {

namespace {
ros::Time receive_time() {
  const ros::WallTime now = ros::WallTime::now();
  return ros::Time(now.sec, now.nsec);
}
}  // namespace

DemoInfo demo_info(const GetInfo::Response& sim, const std::string& source) {
  DemoInfo info;
  info.header.stamp = ros::Time::now();
  info.task = sim.task;
  info.observation_dim = sim.observation_dim;
  info.action_dim = sim.action_dim;
  info.dt = sim.dt;
  info.source = source;
  return info;
}

DemoRecording::DemoRecording(const std::string& bag, const DemoInfo& info,
                             int episodes)
    : writer_(bag), wanted_(episodes) {
  if (episodes < 0) {
    throw DemoBagError("episodes is " + std::to_string(episodes) +
                       "; expected >= 0 (0 records until stopped)");
  }
  writer_.write(receive_time(), info);
}

void DemoRecording::add(const Observation& observation) {
  if (done()) return;
  writer_.write(receive_time(), observation);
  if (observation.step == 0) started_.insert(observation.episode);
  if ((observation.terminated || observation.truncated) &&
      started_.erase(observation.episode) > 0) {
    ++finished_;
    steps_ += observation.step;
  }
}

void DemoRecording::add(const Action& action) {
  if (!done()) writer_.write(receive_time(), action);
}

void DemoRecording::add(const sensor_msgs::JointState& joints) {
  if (!done()) writer_.write(receive_time(), joints);
}

void DemoRecording::add(const rosgraph_msgs::Clock& clock) {
  if (!done()) writer_.write(receive_time(), clock);
}

}  // namespace hairl
