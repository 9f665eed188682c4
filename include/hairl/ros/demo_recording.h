// One demonstration recording in progress: the demo topics written to a
// bag, whole episodes counted. demo_recorder and trainer_node's
// ~record_demos both record through it.
#pragma once

#include <hairl/GetInfo.h>
#include <ros/node_handle.h>
#include <ros/subscriber.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_set>
#include <variant>
#include <vector>

#include "hairl/ros/demo_bag.h"

namespace hairl {

// A bag's demo_info for the simulator that ~get_info describes.
DemoInfo demo_info(const GetInfo::Response& sim, const std::string& source);

class DemoRecording {
 public:
  // `episodes` whole episodes, or until close() when 0. Throws DemoBagError
  // when the bag cannot be written.
  DemoRecording(const std::string& bag, const DemoInfo& info, int episodes);

  // Each returns without writing once the wanted episodes are in. Bag times
  // are receive times, which keeps the order of actions and observations for
  // controllers that do not stamp their actions. The observation and action
  // ones return true when the message completed a whole episode (an
  // episode's last missing action can complete it after its end), which
  // last_episode() then describes.
  bool add(const Observation& observation);
  bool add(const Action& action);
  void add(const sensor_msgs::JointState& joints);
  void add(const rosgraph_msgs::Clock& clock);

  bool done() const { return wanted_ > 0 && finished_ >= wanted_; }
  // Whole episodes recorded; `skipped()` ended with actions missing (an
  // action counts as missing once the next episode has ended).
  int episodes() const { return finished_; }
  int skipped() const { return skipped_; }
  int wanted() const { return wanted_; }
  uint64_t steps() const { return steps_; }
  // Actions held until the episode they answer ends (a few episodes' worth).
  size_t held_actions() const { return action_stamps_.size(); }
  struct Episode {
    uint64_t id = 0, steps = 0;
  };
  const Episode& last_episode() const { return last_episode_; }
  const std::string& path() const { return writer_.path(); }
  // Closes the bag (renaming BAG.active to BAG).
  void close() { writer_.close(); }

 private:
  DemoBagWriter writer_;
  int wanted_;
  int finished_ = 0;
  int skipped_ = 0;
  uint64_t steps_ = 0;
  Episode last_episode_;
  void finish(const Episode& episode);
  // Episodes seen from their first step, with their observations' stamps:
  // an episode counts only if the policy's action for each of them came in
  // (one sent before this recorder's subscription was connected is lost).
  std::map<uint64_t, std::vector<uint64_t>> started_;
  // The ended episode with actions still to come (they travel on other
  // connections than the observations): the stamps they answer. The reader
  // keeps only episodes with every action, so it counts when the last comes
  // in; once the next episode ends they are lost.
  struct PendingEpisode {
    Episode episode;
    std::unordered_set<uint64_t> missing;
  };
  std::optional<PendingEpisode> pending_;
  // Stamps of the actions not yet matched to an ended episode; an episode's
  // end takes its own and those before it, so the set stays a few episodes
  // long however long the recording.
  std::set<uint64_t> action_stamps_;
  void forget_actions_before(uint64_t stamp);
  bool unstamped_actions_ = false;  // a controller that cannot be checked so

  // While the last wanted episode waits for its late actions, the next
  // episode's messages are held back: written only if one of those actions
  // turns out lost (the next episode then counts instead), so a recording
  // of N episodes holds no start of an N + 1st.
  bool holding() const {
    return wanted_ > 0 && pending_ && finished_ + 1 >= wanted_;
  }
  struct Held {
    ros::Time time;
    std::variant<Observation, sensor_msgs::JointState, rosgraph_msgs::Clock>
        msg;
  };
  std::vector<Held> held_;
  void release_held();
  bool record(const ros::Time& time, const Observation& observation);
};

// Feeds `recording` from the demo topics under `nh` (observation, action,
// joint_states, /clock; TCP_NODELAY), calling `on_episode` after each
// message that completed an episode. demo_recorder and trainer_node's
// ~record_demos record through it; the feed stops when the subscribers go.
std::vector<ros::Subscriber> subscribe_recording(
    ros::NodeHandle& nh, DemoRecording& recording,
    const std::function<void()>& on_episode);

}  // namespace hairl
