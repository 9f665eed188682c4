// A fixed part of a rollout's environment batch that rolls out on its own:
// its environments, its random stream, the policy's normaliser as it stood
// when the rollout began. Slices share nothing while they run, so a pool of
// threads (Collector) or rollout workers can run them, and the batch's
// result depends on the slicing, never on who ran which slice.
#pragma once

#include <ATen/core/Generator.h>

#include <memory>
#include <vector>

#include "hairl/nn/policy.h"
#include "hairl/rl/control_limits.h"
#include "hairl/rl/rollout.h"
#include "hairl/sim/env_batch.h"

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

namespace hairl {

// What one slice collected: its rows of the batch's Rollout (envs = the
// slice's size) and where each finished episode ended, so the batch lists
// episodes in (step, environment) order.
struct SliceRollout {
  Rollout rollout;
  std::vector<int> episode_end_step;  // per finished episode
  std::vector<int> episode_env;       // its environment within the slice
};

class RolloutSlice {
 public:
  // Environments first_env .. first_env + envs - 1 of a batch seeded
  // `seed` (EnvBatch's seeding), and a random stream of its own drawn from
  // `seed` and first_env.
  RolloutSlice(ModelPtr model, std::shared_ptr<const Task> task, int first_env,
               int envs, uint64_t seed);

  // `steps` steps of every environment, sampling from `policy`, which no
  // call changes (normaliser included) and which must be in eval mode. The
  // first `argmax_envs` environments take the argmax option
  // (ActMode::kArgmaxOptions), the others sample both levels. With
  // `clip_actions` the environments receive actions clipped to the control
  // range; the rollout keeps the sampled ones.
  SliceRollout collect(PolicyImpl& policy, int steps, bool clip_actions,
                       int argmax_envs);

  // Into and out of the batch's archive, under the batch's indices: a state
  // saved with one slicing loads only into the same slicing. load() checks
  // everything before it changes anything (std::invalid_argument).
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

  int first_env() const { return first_env_; }
  int envs() const { return batch_.size(); }
  int observation_size() const { return batch_.observation_size(); }
  int action_size() const { return batch_.action_size(); }

 private:
  int first_env_;
  EnvBatch batch_;
  ControlLimits limits_;
  at::Generator generator_;
  torch::Tensor prev_options_;          // (b), N at episode starts
  std::vector<double> episode_return_;  // running, per environment
  std::vector<int> episode_length_;
};

// The batch's rollout from its slices, given in environment order: rows
// interleaved time-major, episodes in (step, environment) order with batch
// indices. Throws std::invalid_argument for no slices or unequal steps.
SliceRollout join_slices(const std::vector<SliceRollout>& slices);

}  // namespace hairl
