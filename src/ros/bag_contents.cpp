#include "bag_contents.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cmath>
#include <fstream>

#include "hairl/core/text.h"
#include "hairl/ros/demo_bag.h"

namespace hairl {

BagContents read_bag(const std::string& path, bool joints) {
  // A recorder writes BAG.active and renames it to BAG when it closes it.
  // A .active file that opens (its recorder was stopped, or it has been
  // reindexed) is read like any bag: the loader keeps whole episodes only.
  const std::string active = ".active";
  const bool unfinished = ends_with(path, active);
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::ifstream recording(path + active, std::ios::binary);
      throw DemoBagError(
          "cannot read bag '" + path + "': no such file" +
          (recording ? "; '" + path + active +
                           "' exists: a recording that did not finish. Load "
                           "that file (after `rosbag reindex " +
                           path + active + "` if its recorder was killed)"
                     : std::string()));
    }
    char magic[8] = {};
    in.read(magic, sizeof(magic));
    if (std::string(magic, sizeof(magic)) != "#ROSBAG ") {
      throw DemoBagError("'" + path + "' is not a rosbag file");
    }
    throw DemoBagError(
        "bag '" + path + "' is " +
        (unfinished ? "a recording whose recorder was killed: it is not "
                      "indexed"
                    : "truncated or not indexed") +
        " (" + e.what() + "); run `rosbag reindex " + path +
        "`, then load it again");
  }
  BagContents contents;
  try {
    std::vector<std::string> topics = {
        DemoTopics::kInfo, DemoTopics::kObservation, DemoTopics::kAction};
    if (joints) topics.push_back(DemoTopics::kJointStates);
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    ros::Time last_stamp;  // of the current run's latest observation
    // Each stamp's observations, by run and bag time: after a restart two
    // runs share stamps, and the recorder may log an action before the
    // observation it answers, so an action is matched after the pass.
    std::map<uint64_t, std::vector<std::pair<int, ros::Time>>> observed;
    for (const rosbag::MessageInstance& m : view) {
      if (auto info = m.instantiate<DemoInfo>()) {
        contents.infos.push_back(*info);
      } else if (auto obs = m.instantiate<Observation>()) {
        if (obs->header.stamp < last_stamp) ++contents.runs;
        last_stamp = obs->header.stamp;
        observed[last_stamp.toNSec()].push_back(
            {contents.runs - 1, m.getTime()});
        auto& steps = contents.episodes[{contents.runs - 1, obs->episode}];
        if (!steps.emplace(obs->step, Step{m.getTime(), *obs}).second) {
          ++contents.repeats;  // the simulator repeated it (resend)
        }
      } else if (auto action = m.instantiate<Action>()) {
        contents.actions.push_back({m.getTime(), *action, contents.runs - 1});
      } else if (auto state = m.instantiate<sensor_msgs::JointState>()) {
        contents.joints.push_back({*state, contents.runs - 1});
      } else {
        throw DemoBagError("bag '" + path + "': topic '" + m.getTopic() +
                           "' has type " + m.getDataType() +
                           "; expected hairl messages");
      }
    }
    // An action belongs to the run of the observation it answers (its
    // stamp) recorded nearest to it; an unstamped one to the run recording
    // when it came.
    for (TimedAction& a : contents.actions) {
      const auto match = observed.find(a.msg.header.stamp.toNSec());
      if (match == observed.end()) continue;
      double nearest = INFINITY;
      for (const auto& [run, time] : match->second) {
        const double gap = std::abs((time - a.time).toSec());
        if (gap < nearest) {
          nearest = gap;
          a.run = run;
        }
      }
    }
  } catch (const rosbag::BagException& e) {
    throw DemoBagError("bag '" + path + "' is damaged or truncated (" +
                       e.what() + "); try `rosbag reindex " + path + "`");
  }
  if (contents.infos.empty()) {
    throw DemoBagError("bag '" + path + "' has no '" +
                       std::string(DemoTopics::kInfo) +
                       "' message: not a hairl demonstration bag (record it "
                       "with record.launch or hairl_import)");
  }
  if (contents.episodes.empty()) {
    throw DemoBagError("bag '" + path + "' has no '" +
                       std::string(DemoTopics::kObservation) + "' messages");
  }
  if (contents.actions.empty()) {
    throw DemoBagError("bag '" + path + "' has no '" +
                       std::string(DemoTopics::kAction) + "' messages");
  }
  return contents;
}

}  // namespace hairl
