// The actuators' control range as LibTorch tensors.
#pragma once

#include <torch/types.h>

#include "hairl/sim/model.h"

namespace hairl {

// Actions clipped to a model's control range, as the simulator executes
// them (the rollouts, and what the discriminator is shown).
class ControlLimits {
 public:
  explicit ControlLimits(const mjModel& model);
  torch::Tensor clip(const torch::Tensor& actions) const;
  const torch::Tensor& low() const { return low_; }
  const torch::Tensor& high() const { return high_; }

 private:
  torch::Tensor low_, high_;  // float, +-infinity where unlimited
};

}  // namespace hairl
