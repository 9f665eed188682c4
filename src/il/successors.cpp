#include "hairl/il/successors.h"

#include <torch/torch.h>

#include <stdexcept>
#include <string>

#include "hairl/rl/rollout.h"
#include "hairl/rl/segments.h"

namespace hairl {

Successors Successors::select(const torch::Tensor& index) const {
  if (!observations.defined()) return {};
  return {observations.index_select(0, index), ended.index_select(0, index)};
}

namespace {
// The successors of a rollout's `steps`, given its `last` observations and
// the final ones where the time limit cut (`truncation`), in their space.
Successors successors_of(const Rollout& rollout, const torch::Tensor& steps,
                         const torch::Tensor& last,
                         const torch::Tensor& truncation) {
  const torch::Tensor next = torch::cat({steps.slice(0, rollout.envs), last});
  return {torch::where(rollout.truncated.unsqueeze(1), truncation, next),
          rollout.terminated};
}
}  // namespace

Successors rollout_successors(const Rollout& rollout) {
  return successors_of(rollout, rollout.observations, rollout.last_observations,
                       rollout.truncation_observations);
}

Successors raw_rollout_successors(const Rollout& rollout) {
  return successors_of(rollout, rollout.raw_observations,
                       rollout.raw_last_observations,
                       rollout.raw_truncation_observations);
}

Successors demo_successors(const torch::Tensor& normalized,
                           const Segments& episodes,
                           const std::vector<bool>& terminated) {
  if (terminated.size() != episodes.lengths.size()) {
    throw std::logic_error(
        "demo_successors: " + std::to_string(terminated.size()) +
        " termination flags for " + std::to_string(episodes.lengths.size()) +
        " episodes");
  }
  torch::Tensor next = normalized.roll(-1, 0);
  torch::Tensor ended = torch::zeros({normalized.size(0)}, torch::kBool);
  for (int64_t e = 0; e < episodes.count(); ++e) {
    const int64_t last = episodes.row(e, episodes.lengths[e] - 1);
    if (terminated[static_cast<size_t>(e)]) {
      ended[last] = true;
    } else {
      next[last] = normalized[last];
    }
  }
  return {next, ended};
}

}  // namespace hairl
