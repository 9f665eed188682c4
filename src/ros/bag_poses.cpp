#include "hairl/ros/bag_poses.h"

#include <algorithm>
#include <map>

#include "bag_contents.h"
#include "hairl/ros/demo_bag.h"

namespace hairl {

BagPoses read_bag_poses(const std::string& path, int max_episodes) {
  const BagContents contents = read_bag(path, /*joints=*/true);
  // sim_node stamps a state's joint_states, observation and answering
  // action alike; stamps repeat only across simulator runs.
  using RunStamp = std::pair<int, uint64_t>;
  std::map<RunStamp, std::pair<EpisodeKey, uint32_t>> state_of;
  std::map<EpisodeKey, std::map<uint32_t, double>> return_at;
  for (const auto& [key, steps] : contents.episodes) {
    double so_far = 0.0;
    for (const auto& [step, s] : steps) {
      so_far += s.msg.reward;
      return_at[key][step] = so_far;
      state_of[{key.first, s.msg.header.stamp.toNSec()}] = {key, step};
    }
  }
  std::map<RunStamp, int> option_at;
  for (const TimedAction& a : contents.actions) {
    option_at[{a.run, a.msg.header.stamp.toNSec()}] = a.msg.option;
  }

  BagPoses poses;
  poses.task = contents.infos.front().task;
  std::map<EpisodeKey, size_t> index;  // into poses.episodes
  std::vector<double> gaps;
  uint64_t last_stamp = 0;
  for (const TimedJoints& j : contents.joints) {
    const uint64_t stamp = j.msg.header.stamp.toNSec();
    const auto state = state_of.find({j.run, stamp});
    if (state == state_of.end()) continue;  // no observation: not a step
    const auto [key, step] = state->second;
    auto slot = index.find(key);
    if (slot == index.end()) {
      if (max_episodes > 0 &&
          static_cast<int>(poses.episodes.size()) == max_episodes) {
        continue;
      }
      slot = index.emplace(key, poses.episodes.size()).first;
      poses.episodes.push_back({key.second, {}});
    } else if (stamp > last_stamp) {
      gaps.push_back((stamp - last_stamp) * 1e-9);
    }
    last_stamp = stamp;
    const auto option = option_at.find({j.run, stamp});
    poses.episodes[slot->second].poses.push_back(
        {j.msg.name, j.msg.position,
         option == option_at.end() ? -1 : option->second,
         return_at[key][step]});
  }
  if (poses.episodes.empty()) {
    throw DemoBagError(
        "bag '" + path + "' has no '" + DemoTopics::kJointStates +
        "' messages stamped like its observations: it holds no poses to "
        "show (bags written by hairl_import have none; record.launch's do)");
  }
  if (gaps.empty()) {
    poses.period = contents.infos.front().dt;
  } else {
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    poses.period = gaps[gaps.size() / 2];
  }
  return poses;
}

}  // namespace hairl
