#include "hairl/rl/segments.h"

#include <torch/torch.h>

#include <algorithm>
#include <numeric>

namespace hairl {

int64_t Segments::rows() const {
  return std::accumulate(lengths.begin(), lengths.end(), int64_t{0});
}

int64_t Segments::longest() const {
  return lengths.empty() ? 0
                         : *std::max_element(lengths.begin(), lengths.end());
}

Segments rollout_segments(const torch::Tensor& prev_options, int steps,
                          int envs, int initial_option) {
  const torch::Tensor prev = prev_options.contiguous();
  const int64_t* p = prev.data_ptr<int64_t>();
  Segments segments;
  segments.stride = envs;
  for (int b = 0; b < envs; ++b) {
    int start = 0;
    for (int t = 1; t <= steps; ++t) {
      if (t == steps || p[t * envs + b] == initial_option) {
        segments.starts.push_back(start * envs + b);
        segments.lengths.push_back(t - start);
        start = t;
      }
    }
  }
  return segments;
}

torch::Tensor previous_options(const torch::Tensor& options,
                               const Segments& segments, int initial_option) {
  const torch::Tensor current = options.contiguous();
  torch::Tensor prev = torch::empty_like(current);
  const int64_t* c = current.data_ptr<int64_t>();
  int64_t* p = prev.data_ptr<int64_t>();
  for (int64_t i = 0; i < segments.count(); ++i) {
    p[segments.row(i, 0)] = initial_option;
    for (int64_t t = 1; t < segments.lengths[i]; ++t) {
      p[segments.row(i, t)] = c[segments.row(i, t - 1)];
    }
  }
  return prev;
}

}  // namespace hairl
