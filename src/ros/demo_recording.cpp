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

bool DemoRecording::add(const Observation& observation) {
  if (done()) return false;
  writer_.write(receive_time(), observation);
  if (observation.step == 0) started_[observation.episode].clear();
  const auto episode = started_.find(observation.episode);
  if (episode == started_.end()) return false;
  if (!observation.terminated && !observation.truncated) {
    episode->second.push_back(observation.header.stamp.toNSec());
    return false;
  }
  const std::vector<uint64_t> stamps = std::move(episode->second);
  started_.erase(episode);
  // Earlier episodes' actions would have come in by now: lost.
  skipped_ += static_cast<int>(pending_.size());
  pending_.clear();
  pending_stamps_.clear();
  if (unstamped_actions_ || stamps.empty()) {
    finish(observation.episode, observation.step);
    return true;
  }
  // Actions travel on other connections than the observations, so some may
  // still be on their way: the episode counts once the last of them is in.
  PendingEpisode pending{{}, observation.step};
  for (const uint64_t stamp : stamps) {
    if (action_stamps_.count(stamp) == 0) pending.missing.insert(stamp);
  }
  if (pending.missing.empty()) {
    finish(observation.episode, observation.step);
    return true;
  }
  for (const uint64_t stamp : pending.missing) {
    pending_stamps_[stamp] = observation.episode;
  }
  pending_[observation.episode] = std::move(pending);
  return false;
}

void DemoRecording::finish(uint64_t episode, uint64_t steps) {
  ++finished_;
  steps_ += steps;
  last_episode_ = {episode, steps};
}

bool DemoRecording::add(const Action& action) {
  if (done()) return false;
  writer_.write(receive_time(), action);
  if (action.header.stamp.isZero()) {
    unstamped_actions_ = true;
    return false;
  }
  const uint64_t stamp = action.header.stamp.toNSec();
  action_stamps_.insert(stamp);
  const auto owner = pending_stamps_.find(stamp);
  if (owner == pending_stamps_.end()) return false;
  const auto episode = pending_.find(owner->second);
  pending_stamps_.erase(owner);
  episode->second.missing.erase(stamp);
  if (!episode->second.missing.empty()) return false;
  finish(episode->first, episode->second.steps);
  pending_.erase(episode);
  return true;
}

void DemoRecording::add(const sensor_msgs::JointState& joints) {
  if (!done()) writer_.write(receive_time(), joints);
}

void DemoRecording::add(const rosgraph_msgs::Clock& clock) {
  if (!done()) writer_.write(receive_time(), clock);
}

}  // namespace hairl
