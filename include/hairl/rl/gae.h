// Generalised advantage estimation over a time-major (T, B) rollout.
#pragma once

#include <torch/types.h>

namespace hairl {

struct Advantages {
  torch::Tensor advantages;  // (T*B)
  torch::Tensor returns;     // (T*B) advantages + values: the critic's target
};

// rewards, values and episode_end are (T*B), row t * B + b; last_value is
// (B). Where an episode ended at step t the chain is cut: a truncated
// episode's bootstrap must already be in its reward (r + gamma V(s_final)).
Advantages compute_gae(const torch::Tensor& rewards,
                       const torch::Tensor& values,
                       const torch::Tensor& episode_end,
                       const torch::Tensor& last_value, int steps, int envs,
                       double gamma, double lambda);

}  // namespace hairl
