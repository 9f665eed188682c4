#include "hairl/ros/demo_recording.h"

#include <ros/time.h>

#include <algorithm>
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
  if (holding() && !observation.terminated && !observation.truncated) {
    held_.push_back({receive_time(), observation});
    return false;
  }
  release_held();
  return record(receive_time(), observation);
}

void DemoRecording::release_held() {
  std::vector<Held> held = std::move(held_);
  held_.clear();
  for (const Held& h : held) {
    if (const auto* o = std::get_if<Observation>(&h.msg)) {
      record(h.time, *o);
    } else if (const auto* j = std::get_if<sensor_msgs::JointState>(&h.msg)) {
      writer_.write(h.time, *j);
    } else {
      writer_.write(h.time, std::get<rosgraph_msgs::Clock>(h.msg));
    }
  }
}

bool DemoRecording::record(const ros::Time& time,
                           const Observation& observation) {
  writer_.write(time, observation);
  if (observation.step == 0) started_[observation.episode].clear();
  const auto episode = started_.find(observation.episode);
  if (episode == started_.end()) return false;
  if (!observation.terminated && !observation.truncated) {
    episode->second.push_back(observation.header.stamp.toNSec());
    return false;
  }
  const std::vector<uint64_t> stamps = std::move(episode->second);
  started_.erase(episode);
  // An earlier episode's actions would have come in by now: lost.
  if (pending_) ++skipped_;
  pending_.reset();
  if (unstamped_actions_ || stamps.empty()) {
    finish({observation.episode, observation.step});
    return true;
  }
  // Actions travel on other connections than the observations, so some may
  // still be on their way: the episode counts once the last of them is in.
  PendingEpisode pending{{observation.episode, observation.step}, {}};
  for (const uint64_t stamp : stamps) {
    if (action_stamps_.erase(stamp) == 0) pending.missing.insert(stamp);
  }
  forget_actions_before(stamps.front());
  if (pending.missing.empty()) {
    finish(pending.episode);
    return true;
  }
  pending_ = std::move(pending);
  return false;
}

void DemoRecording::forget_actions_before(uint64_t stamp) {
  // Actions answering no episode seen from its start (the one under way when
  // recording began, or one left unfinished) are never looked up.
  for (const auto& episode : started_) {
    if (!episode.second.empty()) {
      stamp = std::min(stamp, episode.second.front());
    }
  }
  action_stamps_.erase(action_stamps_.begin(),
                       action_stamps_.lower_bound(stamp));
}

void DemoRecording::finish(const Episode& episode) {
  ++finished_;
  steps_ += episode.steps;
  last_episode_ = episode;
}

bool DemoRecording::add(const Action& action) {
  if (done()) return false;
  writer_.write(receive_time(), action);
  if (action.header.stamp.isZero()) {
    unstamped_actions_ = true;
    return false;
  }
  const uint64_t stamp = action.header.stamp.toNSec();
  if (!pending_ || pending_->missing.erase(stamp) == 0) {
    action_stamps_.insert(stamp);
    return false;
  }
  if (!pending_->missing.empty()) return false;
  finish(pending_->episode);
  pending_.reset();
  return true;
}

void DemoRecording::add(const sensor_msgs::JointState& joints) {
  if (done()) return;
  if (holding()) {
    held_.push_back({receive_time(), joints});
  } else {
    writer_.write(receive_time(), joints);
  }
}

void DemoRecording::add(const rosgraph_msgs::Clock& clock) {
  if (done()) return;
  if (holding()) {
    held_.push_back({receive_time(), clock});
  } else {
    writer_.write(receive_time(), clock);
  }
}

std::vector<ros::Subscriber> subscribe_recording(
    ros::NodeHandle& nh, DemoRecording& recording,
    const std::function<void()>& on_episode) {
  const auto hints = ros::TransportHints().tcpNoDelay();
  DemoRecording* r = &recording;
  std::vector<ros::Subscriber> subs;
  subs.push_back(nh.subscribe<Observation>(
      DemoTopics::kObservation, 1000,
      [r, on_episode](const Observation::ConstPtr& m) {
        if (r->add(*m)) on_episode();
      },
      ros::VoidConstPtr(), hints));
  subs.push_back(nh.subscribe<Action>(
      DemoTopics::kAction, 1000,
      [r, on_episode](const Action::ConstPtr& m) {
        if (r->add(*m)) on_episode();
      },
      ros::VoidConstPtr(), hints));
  subs.push_back(nh.subscribe<sensor_msgs::JointState>(
      DemoTopics::kJointStates, 1000,
      [r](const sensor_msgs::JointState::ConstPtr& m) { r->add(*m); },
      ros::VoidConstPtr(), hints));
  subs.push_back(nh.subscribe<rosgraph_msgs::Clock>(
      DemoTopics::kClock, 1000,
      [r](const rosgraph_msgs::Clock::ConstPtr& m) { r->add(*m); },
      ros::VoidConstPtr(), hints));
  return subs;
}

}  // namespace hairl
