// One demonstration recording in progress: the demo topics written to a
// bag, whole episodes counted. demo_recorder and trainer_node's
// ~record_demos both record through it.
#pragma once

#include <hairl/GetInfo.h>

#include <cstdint>
#include <set>
#include <string>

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
  // controllers that do not stamp their actions.
  void add(const Observation& observation);
  void add(const Action& action);
  void add(const sensor_msgs::JointState& joints);
  void add(const rosgraph_msgs::Clock& clock);

  bool done() const { return wanted_ > 0 && finished_ >= wanted_; }
  int episodes() const { return finished_; }
  int wanted() const { return wanted_; }
  uint64_t steps() const { return steps_; }
  const std::string& path() const { return writer_.path(); }
  // Closes the bag (renaming BAG.active to BAG).
  void close() { writer_.close(); }

 private:
  DemoBagWriter writer_;
  int wanted_;
  int finished_ = 0;
  uint64_t steps_ = 0;
  std::set<uint64_t> started_;  // episodes seen from their first step
};

}  // namespace hairl
