// The poses a demonstration bag recorded on joint_states, episode by
// episode, with the option and the return so far at each: what a film of
// demonstrations needs. Bags written by hairl_import carry no poses.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hairl {

struct BagPose {
  std::vector<std::string> names;  // joint-state variables (sim/model.h)
  std::vector<double> positions;
  int option = -1;              // of the action answering this state
  double episode_return = 0.0;  // rewards up to this state
};

struct BagEpisode {
  uint64_t episode = 0;  // the simulator's episode id
  std::vector<BagPose> poses;
};

struct BagPoses {
  std::string task;     // as demo_info names it
  double period = 0.0;  // simulated seconds between poses (the median gap)
  std::vector<BagEpisode> episodes;  // in the order they were recorded
};

// The first `max_episodes` episodes with poses (0: all). Throws
// DemoBagError naming the bag and the problem, as load_demo_bags does, and
// when the bag has no joint_states matching its observations.
BagPoses read_bag_poses(const std::string& path, int max_episodes = 0);

}  // namespace hairl
