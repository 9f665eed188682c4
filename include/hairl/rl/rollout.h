// A batch of on-policy experience: T steps of B environments, flattened
// time-major (row t * B + b), as the policy saw it (normalised observations)
// and as the environments gave it.
#pragma once

#include <torch/types.h>

#include <vector>

namespace hairl {

struct Rollout {
  int steps = 0;               // T
  int envs = 0;                // B
  torch::Tensor observations;  // (T*B, D) normalised, float
  // (T*B, D) float, before normalisation: for the normaliser's update after
  // the rollout and for rewards with a normaliser of their own.
  torch::Tensor raw_observations;
  torch::Tensor prev_options;  // (T*B) long; N marks an episode's first step
  torch::Tensor options;       // (T*B) long
  // (T*B) bool: the high level drew this option; false where it was the
  // argmax (Collector's argmax_option_envs), which the high level does not
  // learn from.
  torch::Tensor options_sampled;
  torch::Tensor actions;  // (T*B, A) as sampled (before clipping)
  torch::Tensor log_prob_high, log_prob_low;  // (T*B) at collection
  torch::Tensor value_high;   // (T*B) V(S, Z_prev) = sum pi_theta Q
  torch::Tensor value_low;    // (T*B) Q(S, Z)
  torch::Tensor env_rewards;  // (T*B) the task's reward
  torch::Tensor terminated;   // (T*B) bool
  torch::Tensor truncated;    // (T*B) bool: cut by the time limit
  // V(S_final, Z) where truncated (for the bootstrap), 0 elsewhere.
  torch::Tensor truncation_value;  // (T*B)
  // S_final normalised as `observations` where truncated, 0 elsewhere: the
  // successor of a step the time limit cut (the next row starts anew).
  torch::Tensor truncation_observations;  // (T*B, D)
  // The same before normalisation, for rewards with a normaliser of their
  // own (a learned reward's potential, il/learned_reward.h).
  torch::Tensor raw_truncation_observations;  // (T*B, D)
  // V(S_T, Z_{T-1}) after the last step, to bootstrap the unfinished tail.
  torch::Tensor last_value;  // (B)
  // S_T normalised as `observations`: with them, each step's successor.
  torch::Tensor last_observations;      // (B, D)
  torch::Tensor raw_last_observations;  // (B, D): the same, raw

  // Episodes that finished during the rollout: true return and length.
  std::vector<double> episode_returns;
  std::vector<int> episode_lengths;
};

// The Rollout's tensors by name, for whatever walks all of them (joining
// slices, encoding a worker's result, comparing rollouts): per_step ones
// have a row per step and environment, the others one per environment.
struct RolloutTensor {
  const char* name;
  torch::Tensor Rollout::*field;
  bool per_step;
};
inline const std::vector<RolloutTensor>& rollout_tensors() {
  static const std::vector<RolloutTensor> tensors = {
      {"observations", &Rollout::observations, true},
      {"raw_observations", &Rollout::raw_observations, true},
      {"prev_options", &Rollout::prev_options, true},
      {"options", &Rollout::options, true},
      {"options_sampled", &Rollout::options_sampled, true},
      {"actions", &Rollout::actions, true},
      {"log_prob_high", &Rollout::log_prob_high, true},
      {"log_prob_low", &Rollout::log_prob_low, true},
      {"value_high", &Rollout::value_high, true},
      {"value_low", &Rollout::value_low, true},
      {"env_rewards", &Rollout::env_rewards, true},
      {"terminated", &Rollout::terminated, true},
      {"truncated", &Rollout::truncated, true},
      {"truncation_value", &Rollout::truncation_value, true},
      {"truncation_observations", &Rollout::truncation_observations, true},
      {"raw_truncation_observations", &Rollout::raw_truncation_observations,
       true},
      {"last_value", &Rollout::last_value, false},
      {"last_observations", &Rollout::last_observations, false},
      {"raw_last_observations", &Rollout::raw_last_observations, false}};
  return tensors;
}

}  // namespace hairl
