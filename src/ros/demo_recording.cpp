#include "hairl/ros/demo_recording.h"

#include <ros/time.h>

#include <utility>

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
  const std::vector<uint64_t> stamps = std::move(episode->second);
  started_.erase(episode);
  // An earlier episode's last action would have come in by now: lost.
  skipped_ += static_cast<int>(awaiting_last_action_.size());
  awaiting_last_action_.clear();
  if (unstamped_actions_ || stamps.empty()) {
    finish(observation.step);
    return;
  }
  // The last step's action may still be on its way; every earlier one must
  // have arrived.
  for (size_t i = 0; i + 1 < stamps.size(); ++i) {
    if (action_stamps_.count(stamps[i]) == 0) {
      ++skipped_;
      return;
    }
  }
  if (action_stamps_.count(stamps.back()) > 0) {
    finish(observation.step);
  } else {
    awaiting_last_action_[stamps.back()] = observation.step;
  }
}

void DemoRecording::finish(uint64_t steps) {
  ++finished_;
  steps_ += steps;
}

void DemoRecording::add(const Action& action) {
  if (done()) return;
  writer_.write(receive_time(), action);
  if (action.header.stamp.isZero()) {
    unstamped_actions_ = true;
    return;
  }
  const uint64_t stamp = action.header.stamp.toNSec();
  action_stamps_.insert(stamp);
  const auto awaiting = awaiting_last_action_.find(stamp);
  if (awaiting != awaiting_last_action_.end()) {
    finish(awaiting->second);
    awaiting_last_action_.erase(awaiting);
  }
}

void DemoRecording::add(const sensor_msgs::JointState& joints) {
  if (!done()) writer_.write(receive_time(), joints);
}

void DemoRecording::add(const rosgraph_msgs::Clock& clock) {
  if (!done()) writer_.write(receive_time(), clock);
}

}  // namespace hairl
