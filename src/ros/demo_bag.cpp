#include "hairl/ros/demo_bag.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "bag_contents.h"
#include "hairl/sim/task.h"

namespace hairl {

DemoBagWriter::DemoBagWriter(const std::string& path)
    : path_(path), bag_(std::make_unique<rosbag::Bag>()) {
  try {
    bag_->open(path_ + ".active", rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw DemoBagError("cannot write bag '" + path_ + ".active': " + e.what());
  }
}

DemoBagWriter::~DemoBagWriter() {
  if (bag_->isOpen()) bag_->close();  // stays .active: it is not complete
}

void DemoBagWriter::write(const ros::Time& time, const DemoInfo& info) {
  bag_->write(DemoTopics::kInfo, time, info);
}
void DemoBagWriter::write(const ros::Time& time, const Observation& obs) {
  bag_->write(DemoTopics::kObservation, time, obs);
}
void DemoBagWriter::write(const ros::Time& time, const Action& action) {
  bag_->write(DemoTopics::kAction, time, action);
}

void DemoBagWriter::write(const ros::Time& time,
                          const sensor_msgs::JointState& joints) {
  bag_->write(DemoTopics::kJointStates, time, joints);
}
void DemoBagWriter::write(const ros::Time& time,
                          const rosgraph_msgs::Clock& clock) {
  bag_->write(DemoTopics::kClock, time, clock);
}

void DemoBagWriter::close() {
  if (!bag_->isOpen()) return;
  bag_->close();
  if (std::rename((path_ + ".active").c_str(), path_.c_str()) != 0) {
    throw DemoBagError("cannot move '" + path_ + ".active' to '" + path_ + "'");
  }
}

void write_demo_bag(const std::string& path, const Demonstrations& demos,
                    double dt, const std::string& source) {
  DemoBagWriter writer(path);
  ros::Time clock(1.0);  // bag times: one tick per step
  DemoInfo info;
  info.task = demos.task;
  info.observation_dim = demos.observation_size;
  info.action_dim = demos.action_size;
  info.dt = dt;
  info.source = source;
  writer.write(clock, info);
  for (size_t e = 0; e < demos.episodes.size(); ++e) {
    const DemoEpisode& episode = demos.episodes[e];
    const int length = episode.length();
    const bool labelled = static_cast<int>(episode.options.size()) == length;
    const bool rewarded = episode.rewards.size() == length;
    for (int t = 0; t <= length; ++t) {
      Observation obs;
      obs.header.stamp = clock;
      obs.episode = e + 1;
      obs.step = static_cast<uint32_t>(t);
      obs.episode_time = t * dt;
      obs.reward = t > 0 && rewarded ? episode.rewards[t - 1] : 0.0;
      if (t < length) {
        const auto row = episode.observations.row(t);
        obs.observation.assign(row.data(), row.data() + row.size());
      } else {
        // The terminal observation closes the episode; it has no state.
        obs.terminated = episode.terminated;
        obs.truncated = !episode.terminated;
      }
      writer.write(clock, obs);
      if (t < length) {
        Action action;
        action.header.stamp = clock;
        const auto row = episode.actions.row(t);
        action.action.assign(row.data(), row.data() + row.size());
        action.option = labelled ? episode.options[t] : -1;
        writer.write(clock, action);
      }
      clock += ros::Duration(dt);
    }
  }
  writer.close();
}

namespace {
void check_finite(const std::vector<double>& values, const std::string& what) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw DemoBagError(what + " has a non-finite value at index " +
                         std::to_string(i));
    }
  }
}

}  // namespace

Demonstrations load_demo_bags(const std::vector<std::string>& paths,
                              const std::string& expected_task,
                              DemoLoadReport* report) {
  if (paths.empty()) throw DemoBagError("no demonstration bags given");
  DemoLoadReport local;
  DemoLoadReport& r = report ? *report : local;
  r = DemoLoadReport();
  Demonstrations all;
  for (const std::string& path : paths) {
    BagContents bag = read_bag(path);
    const DemoInfo& info = bag.infos.front();
    if (!expected_task.empty() && !same_base_task(info.task, expected_task)) {
      throw DemoBagError("bag '" + path + "' holds " + info.task +
                         " demonstrations; expected " + expected_task);
    }
    Demonstrations demos;
    demos.task = info.task;
    demos.observation_size = static_cast<int>(info.observation_dim);
    demos.action_size = static_cast<int>(info.action_dim);
    r.repeats_dropped += bag.repeats;

    // A policy stamps its actions with the observation they answer. Its
    // answer to a zero-stamped observation (simulated time 0, in bags
    // recorded before the simulator's clock started one step in) is
    // stamped zero too, so one nonzero stamp makes the whole bag stamped:
    // each step's action is then the one with its stamp, never one that
    // happened to be held when the next observation came in, since actions
    // and observations travel on different connections.
    std::map<std::pair<int, uint64_t>, const Action*> by_stamp;
    bool stamped = false;
    for (const auto& a : bag.actions) {
      by_stamp[{a.run, a.msg.header.stamp.toNSec()}] = &a.msg;
      stamped |= !a.msg.header.stamp.isZero();
    }
    if (bag.runs > 1) {
      r.warnings.push_back("bag '" + path + "' spans " +
                           std::to_string(bag.runs) +
                           " simulator runs (the simulator restarted while "
                           "recording); their episodes are kept apart");
    }
    // An unstamped controller's action for a step is the one it held when
    // the next observation was recorded.
    auto held_at = [&](const ros::Time& time) -> const Action* {
      const auto it = std::upper_bound(
          bag.actions.begin(), bag.actions.end(), time,
          [](const ros::Time& t, const TimedAction& a) { return t < a.time; });
      return it == bag.actions.begin() ? nullptr : &std::prev(it)->msg;
    };
    for (const auto& [key, steps] : bag.episodes) {
      const auto [run, id] = key;
      // Episodes of a later simulator run are named with their run.
      const std::string name =
          std::to_string(id) +
          (run > 0 ? " of simulator run " + std::to_string(run + 1) : "");
      const std::string where = "bag '" + path + "', episode " + name;
      const Step& last = steps.rbegin()->second;
      if (!last.msg.terminated && !last.msg.truncated) {
        ++r.incomplete_dropped;
        continue;
      }
      const uint32_t length = last.msg.step;
      if (steps.begin()->first != 0 || steps.size() != length + 1) {
        ++r.gaps_dropped;
        continue;
      }
      if (length == 0) {  // terminal at its first observation: no step
        ++r.empty_dropped;
        continue;
      }
      DemoEpisode episode;
      episode.source = path + "#" + std::to_string(id) +
                       (run > 0 ? "@" + std::to_string(run + 1) : "");
      episode.terminated = last.msg.terminated;
      episode.observations.resize(length, demos.observation_size);
      episode.actions.resize(length, demos.action_size);
      episode.rewards.resize(length);
      bool labelled = true;
      std::vector<int> options;
      for (uint32_t t = 0; t < length; ++t) {
        const Step& step = steps.at(t);
        const Step& next = steps.at(t + 1);
        const std::string at = where + ", step " + std::to_string(t);
        if (step.msg.observation.size() !=
            static_cast<size_t>(demos.observation_size)) {
          throw DemoBagError(at + ": observation has " +
                             std::to_string(step.msg.observation.size()) +
                             " values; " + demos.task + " has " +
                             std::to_string(demos.observation_size));
        }
        check_finite(step.msg.observation, at + ": the observation");
        // A stamped step without its action lost it; an older action must
        // not stand in for it.
        const auto found = by_stamp.find({run, step.msg.header.stamp.toNSec()});
        const Action* action = !stamped                  ? held_at(next.time)
                               : found != by_stamp.end() ? found->second
                                                         : nullptr;
        if (action == nullptr) break;  // counted and dropped below
        if (action->action.size() != static_cast<size_t>(demos.action_size)) {
          throw DemoBagError(at + ": action has " +
                             std::to_string(action->action.size()) +
                             " values; " + demos.task + " has " +
                             std::to_string(demos.action_size));
        }
        check_finite(action->action, at + ": the action");
        episode.observations.row(t) = Eigen::Map<const Eigen::RowVectorXd>(
            step.msg.observation.data(), demos.observation_size);
        episode.actions.row(t) = Eigen::Map<const Eigen::RowVectorXd>(
            action->action.data(), demos.action_size);
        episode.rewards[t] = next.msg.reward;
        labelled &= action->option >= 0;
        options.push_back(action->option);
      }
      if (options.size() < length) {
        ++r.unanswered_dropped;
        continue;
      }
      if (labelled) episode.options = std::move(options);
      demos.episodes.push_back(std::move(episode));
    }
    try {
      all.append(std::move(demos));
    } catch (const std::invalid_argument& e) {
      throw DemoBagError("bag '" + path + "': " + e.what());
    }
  }
  r.episodes = static_cast<int>(all.episodes.size());
  if (r.incomplete_dropped > 0) {
    r.warnings.push_back(std::to_string(r.incomplete_dropped) +
                         " incomplete episode(s) dropped (no terminal "
                         "observation: the recording stopped mid-episode)");
  }
  if (r.gaps_dropped > 0) {
    r.warnings.push_back(std::to_string(r.gaps_dropped) +
                         " episode(s) with gaps in their step indices dropped");
  }
  if (r.empty_dropped > 0) {
    r.warnings.push_back(std::to_string(r.empty_dropped) +
                         " episode(s) without a step dropped (terminal at "
                         "their first observation)");
  }
  if (r.unanswered_dropped > 0) {
    r.warnings.push_back(std::to_string(r.unanswered_dropped) +
                         " episode(s) with a step that has no recorded action "
                         "dropped");
  }
  if (all.episodes.empty()) {
    throw DemoBagError("no complete episode in the given bag(s)");
  }
  return all;
}

}  // namespace hairl
