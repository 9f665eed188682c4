// Episodes inside flat tensors: sequence i's step t is row
// starts[i] + t * stride. Demonstrations are stored episode after episode
// (stride 1); a time-major rollout of B environments has stride B.
#pragma once

#include <torch/types.h>

#include <cstdint>
#include <vector>

namespace hairl {

struct Segments {
  std::vector<int64_t> starts;
  std::vector<int64_t> lengths;
  int64_t stride = 1;

  int64_t count() const { return static_cast<int64_t>(starts.size()); }
  int64_t row(int64_t sequence, int64_t t) const {
    return starts[sequence] + t * stride;
  }
  int64_t rows() const;
  int64_t longest() const;
};

// The episode pieces of a (steps x envs) time-major rollout: a new piece
// starts where prev_options is `initial_option` (an episode's first step)
// and at the rollout's first step.
Segments rollout_segments(const torch::Tensor& prev_options, int steps,
                          int envs, int initial_option);

// Z_{t-1} for every row: `initial_option` at a sequence's first step.
torch::Tensor previous_options(const torch::Tensor& options,
                               const Segments& segments, int initial_option);

}  // namespace hairl
