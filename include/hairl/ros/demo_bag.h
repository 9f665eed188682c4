// Demonstration bags: the package's topics (observation, action,
// demo_info) written with rosbag and read back into hairl::Demonstrations.
// Needs no ROS master; this adapter is the only place that knows the bag
// layout.
#pragma once

#include <hairl/Action.h>
#include <hairl/DemoInfo.h>
#include <hairl/Observation.h>
#include <ros/time.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hairl/il/demonstrations.h"

namespace rosbag {
class Bag;
}

namespace hairl {

// A demonstration bag that cannot be used, with the file and the reason.
class DemoBagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Topic names inside demonstration bags.
struct DemoTopics {
  static constexpr const char* kObservation = "observation";
  static constexpr const char* kAction = "action";
  static constexpr const char* kInfo = "demo_info";
  static constexpr const char* kJointStates = "joint_states";
  static constexpr const char* kClock = "/clock";
};

// Writes to `path`.active and renames it to `path` on close(), so that a bag
// at `path` is always complete. Destroyed without close() (an error), it
// leaves the `.active` file as evidence, never a bag at `path`.
class DemoBagWriter {
 public:
  explicit DemoBagWriter(const std::string& path);  // throws DemoBagError
  ~DemoBagWriter();
  DemoBagWriter(const DemoBagWriter&) = delete;
  DemoBagWriter& operator=(const DemoBagWriter&) = delete;

  void write(const ros::Time& time, const DemoInfo& info);
  void write(const ros::Time& time, const Observation& observation);
  void write(const ros::Time& time, const Action& action);
  // For users' tools (rqt_bag, rostopic echo -b) and hairl_render's films.
  void write(const ros::Time& time, const sensor_msgs::JointState& joints);
  void write(const ros::Time& time, const rosgraph_msgs::Clock& clock);
  void close();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<rosbag::Bag> bag_;
};

// Writes whole episodes as a demonstration bag (demo_info, then each
// episode's observations and actions, one tick of `dt` per step, and its
// terminal observation, with its options when labelled), closing it
// complete. `source` says who demonstrated. Throws DemoBagError.
void write_demo_bag(const std::string& path, const Demonstrations& demos,
                    double dt, const std::string& source);

// What loading dropped, and why.
struct DemoLoadReport {
  int episodes = 0;
  int incomplete_dropped = 0;  // no terminal observation (recording stopped)
  int gaps_dropped = 0;        // missing step indices
  int empty_dropped = 0;       // terminal at step 0: no action was taken
  int repeats_dropped = 0;     // observations published twice (lockstep resend)
  int unanswered_dropped = 0;  // a step without an action (a message lost)
  std::vector<std::string> warnings;
};

// Reads and combines bags. Episodes are rebuilt from episode id and step
// index whatever the order of the messages; each step's action is the one
// stamped with its observation's stamp, or (for unstamped controllers) the
// last action recorded before the next observation. Throws DemoBagError
// naming the file and the problem for an unreadable, unindexed or truncated
// bag, missing topics, dimensions that differ from demo_info (or from
// `expected_task` when given, or its base task's: sim/task.h), or
// non-finite values.
Demonstrations load_demo_bags(const std::vector<std::string>& paths,
                              const std::string& expected_task = "",
                              DemoLoadReport* report = nullptr);

}  // namespace hairl
