// Lockstep's rule for actions, ROS-free (sim_node holds one): a policy
// copies the observation's stamp into its action, so a stamped action
// answers the observation with that stamp. One stamped like an observation
// that is no longer current (a ~reset came in between, or a resent
// observation was answered twice) is stale: applying it would run two
// control loops at once. An unstamped action (a controller that does not
// copy headers) is always taken.
#pragma once

#include <cstdint>

namespace hairl {

class StaleActionGuard {
 public:
  // A new current observation, stamped `stamp_ns` (never 0).
  void observed(uint64_t stamp_ns) { current_ = stamp_ns; }
  // Whether an action stamped `stamp_ns` (0: unstamped) may step.
  bool accepts(uint64_t stamp_ns) const {
    return stamp_ns == 0 || stamp_ns == current_;
  }
  uint64_t current() const { return current_; }

 private:
  uint64_t current_ = 0;
};

}  // namespace hairl
