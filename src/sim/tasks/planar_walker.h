// What gym's Hopper and Walker2d share: a planar body whose first three
// joints are rootx, rootz and rooty, observed as qpos[1:] followed by
// clip(qvel, -10, 10) and rewarded for forward speed plus staying healthy.
#pragma once

#include <string>

#include "hairl/sim/task.h"

namespace hairl {

class PlanarWalker : public Task {
 public:
  PlanarWalker(std::string name, int joints, int actuators)
      : name_(std::move(name)), joints_(joints), actuators_(actuators) {}

  std::string name() const override { return name_; }
  std::string model_file() const override { return name_ + ".xml"; }
  int frame_skip() const override { return 4; }

  void check_model(const mjModel& model) const override;
  int observation_size(const mjModel& model) const override;
  void randomize_initial_state(const mjModel& model, mjData& data,
                               Rng& rng) const override;
  void observe(const mjModel& model, const mjData& data,
               double* observation) const override;
  double progress(const mjModel&, const mjData& data) const override {
    return data.qpos[0];
  }
  StepOutcome outcome(const mjModel& model, mjData& data,
                      double progress_before, const double* action,
                      double dt) const override;

 protected:
  // gym's is_healthy, on the state after the step.
  virtual bool healthy(const mjModel& model, const mjData& data) const = 0;

 private:
  std::string name_;
  int joints_;
  int actuators_;
};

}  // namespace hairl
