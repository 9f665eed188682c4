// Each step's successor S_{t+1}, for AIRL's shaped f = g + gamma h(S') - h(S)
// (discriminator.shaped), in the normalised space of the steps themselves.
#pragma once

#include <torch/types.h>

#include <vector>

namespace hairl {

struct Rollout;
struct Segments;

struct Successors {
  torch::Tensor observations;  // (N, D): S_{t+1}
  torch::Tensor ended;         // (N) bool: terminated, h(S_{t+1}) is 0

  // These rows (`index`, (K) long); none of none.
  Successors select(const torch::Tensor& index) const;
};

// A rollout's rows are time-major (row t * B + b): S_{t+1} is the row B
// further on, after the last step S_T, and where the time limit cut the
// episode its final state (the row after it is the next episode's start).
Successors rollout_successors(const Rollout& rollout);
// The same before normalisation (the rollout's raw observations).
Successors raw_rollout_successors(const Rollout& rollout);

// A demo's rows are its episodes one after another: S_{t+1} is the next
// row. A terminated episode's last row has none; a truncated one's next
// state was not recorded, and its own state stands in for it.
Successors demo_successors(const torch::Tensor& normalized,
                           const Segments& episodes,
                           const std::vector<bool>& terminated);

}  // namespace hairl
