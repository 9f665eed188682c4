// The messages of one demonstration bag, grouped as the loaders need them:
// private to the hairl_ros library (demo_bag.cpp, bag_poses.cpp), so that
// one place reads a bag's layout and names what is wrong with it.
#pragma once

#include <hairl/Action.h>
#include <hairl/DemoInfo.h>
#include <hairl/Observation.h>
#include <ros/time.h>
#include <sensor_msgs/JointState.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hairl {

struct TimedAction {
  ros::Time time;  // when the bag received it
  Action msg;
  int run = 0;  // the simulator run it answers (see BagContents::runs)
};

struct TimedJoints {
  sensor_msgs::JointState msg;
  int run = 0;  // the simulator run recording when it came
};

struct Step {
  ros::Time time;
  Observation msg;
};

// Messages of one bag, grouped by simulator run and episode id. A
// simulator's clock never goes back, and a restarted one starts again with
// episode 1: an observation stamped before the one before it starts a new
// run, so that two episodes with one id are never merged.
using EpisodeKey = std::pair<int, uint64_t>;  // run, episode id
struct BagContents {
  std::vector<DemoInfo> infos;
  std::map<EpisodeKey, std::map<uint32_t, Step>> episodes;
  int runs = 1;
  std::vector<TimedAction> actions;  // in bag time order
  std::vector<TimedJoints> joints;   // in bag time order, when asked for
  int repeats = 0;
};

// Reads every hairl topic of `path` (joint_states only when `joints`).
// Throws DemoBagError naming the bag and the problem: unreadable, not
// indexed, a topic of another type, no demo_info, no observations or no
// actions.
BagContents read_bag(const std::string& path, bool joints = false);

}  // namespace hairl
