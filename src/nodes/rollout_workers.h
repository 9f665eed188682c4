// The trainer's side of rollout workers (rollout_worker nodes): at every
// rollout it looks up the workers on the ROS graph (one started during a
// run joins at the next iteration), gives each slices to roll out, and
// leaves to the trainer every slice whose worker fails, dies or takes longer
// than the timeout, so the run goes on and its result does not change.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "hairl/rl/slice_job.h"

namespace hairl {

class RosSliceDispatcher : public SliceDispatcher {
 public:
  explicit RosSliceDispatcher(double timeout_seconds);
  bool has_workers() override { return !workers().empty(); }
  std::vector<std::optional<SliceJobResult>> run(
      const std::vector<SliceJob>& jobs) override;

  // The workers' ~rollout_job services on the graph now, sorted, but for
  // those that failed and are still registered at the same address (a
  // SIGKILLed node stays on the master): a worker restarted under the same
  // name comes back at a new one.
  std::vector<std::string> workers();

 private:
  // Shared with calls that outlive a round.
  struct Failures {
    // Leaves `service` out while the master has it where it is now.
    void mark(const std::string& service);
    std::mutex mutex;
    std::map<std::string, std::string> address;  // service -> its address
  };
  double timeout_;
  std::shared_ptr<Failures> failures_ = std::make_shared<Failures>();
};

}  // namespace hairl
