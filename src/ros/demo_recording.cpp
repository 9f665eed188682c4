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
  if (observation.step == 0) started_[observation.episode].clear();
  const auto episode = started_.find(observation.episode);
  if (episode == started_.end()) return;
  if (!observation.terminated && !observation.truncated) {
    episode->second.push_back(observation.header.stamp.toNSec());
    return;
  }
  // The last step's action may still be on its way; every earlier one must
  // have arrived.
  bool whole = true;
  if (!unstamped_actions_) {
    for (size_t i = 0; i + 1 < episode->second.size(); ++i) {
      whole &= action_stamps_.count(episode->second[i]) > 0;
    }
  }
  started_.erase(episode);
  if (whole) {
    ++finished_;
    steps_ += observation.step;
  } else {
    ++skipped_;
  }
}

void DemoRecording::add(const Action& action) {
  if (done()) return;
  writer_.write(receive_time(), action);
  if (action.header.stamp.isZero()) {
    unstamped_actions_ = true;
  } else {
    action_stamps_.insert(action.header.stamp.toNSec());
  }
}

void DemoRecording::add(const sensor_msgs::JointState& joints) {
  if (!done()) writer_.write(receive_time(), joints);
}

void DemoRecording::add(const rosgraph_msgs::Clock& clock) {
  if (!done()) writer_.write(receive_time(), clock);
}

}  // namespace hairl
