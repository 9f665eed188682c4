// On-policy rollouts of a policy on a batch of environments, with batched
// inference: the experience PPO learns from.
#pragma once

#include <memory>
#include <vector>

#include "hairl/nn/policy.h"
#include "hairl/rl/rollout.h"
#include "hairl/sim/env_batch.h"

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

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

class Collector {
 public:
  // `threads` step the environments (EnvBatch); results do not depend on it.
  Collector(ModelPtr model, std::shared_ptr<const Task> task, int envs,
            uint64_t seed, int threads = 1);

  // Runs `steps` steps in every environment, sampling from `policy`. With
  // `update_normalizer` the policy's observation statistics absorb each
  // batch of observations before it is normalised. With `clip_actions` the
  // environments receive actions clipped to the actuators' control range
  // (the rollout keeps the sampled ones, whose log-probabilities PPO needs).
  // The first `argmax_option_envs` environments take the argmax option with
  // a sampled action (ActMode::kArgmaxOptions), the others sample both.
  // Draws from `generator`, or from LibTorch's default one when none is given.
  Rollout collect(PolicyImpl& policy, int steps, bool update_normalizer,
                  bool clip_actions, int argmax_option_envs = 0,
                  c10::optional<at::Generator> generator = c10::nullopt);

  // Everything a resumed run needs to go on bit for bit: each environment's
  // state, the previous options and the running episode returns. load()
  // throws std::invalid_argument (changing nothing) for a state that does
  // not fit.
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

  int envs() const { return batch_.size(); }
  int observation_size() const { return batch_.observation_size(); }
  int action_size() const { return batch_.action_size(); }

 private:
  EnvBatch batch_;
  ControlLimits limits_;
  torch::Tensor prev_options_;          // (B), N at episode starts
  std::vector<double> episode_return_;  // running, per environment
  std::vector<int> episode_length_;
};

}  // namespace hairl
