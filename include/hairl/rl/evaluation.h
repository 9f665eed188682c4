// Evaluation episodes of a policy on the task's true reward.
#pragma once

#include <memory>
#include <vector>

#include "hairl/nn/policy.h"
#include "hairl/sim/env.h"

namespace hairl {

struct EpisodeStats {
  std::vector<double> returns;
  std::vector<int> lengths;
  double mean() const;
  double std() const;  // population standard deviation
  double min() const;
  double max() const;
};

// Runs `episodes` whole episodes; episode i starts from Env seed
// derive_seed(seed, i), so a result is reproducible and independent of the
// training environments. Deterministic: argmax option and mean action.
// Actions are clipped to the control range, as in training.
EpisodeStats evaluate_policy(PolicyImpl& policy, ModelPtr model,
                             std::shared_ptr<const Task> task, int episodes,
                             uint64_t seed, bool deterministic);

}  // namespace hairl
