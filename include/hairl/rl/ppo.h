// Proximal policy optimisation on both levels of an option policy.
//
// The low level is optimised against Q(S, Z) (its state is (S, Z)), the high
// level against V(S, Z_prev) = sum_Z pi_theta(Z | S, Z_prev) Q(S, Z); one
// critic Q is fitted to the low level's returns. Each of the three parameter
// groups has its own Adam optimiser and gradient-norm clip. A flat policy
// (one option) has no high level, and this is plain PPO.
#pragma once

#include <memory>
#include <string>

#include "hairl/core/config.h"
#include "hairl/nn/policy.h"
#include "hairl/rl/rollout.h"

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

namespace hairl {

class ThreadPool;

// The learning rates over a run: linear, to 0 at the last iteration, or
// constant.
enum class LrSchedule { kLinear, kConstant };
const EnumNames<LrSchedule>& enum_names(LrSchedule);

struct PpoConfig {
  int envs = 8;  // environments stepped together
  // Environments per rollout slice (RolloutSlice): a slice rolls out on one
  // thread with its own random stream, so results depend on it, never on
  // the thread count; envs / slice_envs slices is the most threads a
  // rollout can use.
  int slice_envs = 4;
  int steps = 512;  // per environment per iteration
  int epochs = 10;
  int minibatch = 256;
  double gamma = 0.99;
  double lambda = 0.95;  // GAE
  double clip = 0.2;
  double lr_high = 3e-4;
  double lr_low = 3e-4;
  double lr_critic = 3e-4;
  LrSchedule lr_schedule = LrSchedule::kLinear;
  double adam_eps = 1e-5;
  double entropy_high = 0.0;  // entropy bonus weights
  double entropy_low = 0.0;
  double max_grad_norm = 0.5;  // per parameter group
  // Value clipping relative to the spread of the returns: the critic's
  // prediction moves at most value_clip * std(returns) from the rollout's.
  // 0 turns it off. (The reference clips by an absolute +-0.2.)
  double value_clip = 0.0;
  double target_kl = 0.0;  // stop an update's epochs past this KL; 0 = off
  bool normalize_observations = true;
  bool normalize_rewards = true;
  bool clip_actions = true;  // send actions clipped to the control range

  template <class V>
  void visit(V& v) {
    v("envs", envs);
    v("slice_envs", slice_envs);
    v("steps", steps);
    v("epochs", epochs);
    v("minibatch", minibatch);
    v("gamma", gamma);
    v("lambda", lambda);
    v("clip", clip);
    v("lr_high", lr_high);
    v("lr_low", lr_low);
    v("lr_critic", lr_critic);
    v("lr_schedule", lr_schedule);
    v("adam_eps", adam_eps);
    v("entropy_high", entropy_high);
    v("entropy_low", entropy_low);
    v("max_grad_norm", max_grad_norm);
    v("value_clip", value_clip);
    v("target_kl", target_kl);
    v("normalize_observations", normalize_observations);
    v("normalize_rewards", normalize_rewards);
    v("clip_actions", clip_actions);
  }
  void validate() const;
};

struct PpoStats {
  double loss_high = 0, loss_low = 0, loss_value = 0;
  double entropy_high = 0, entropy_low = 0;
  double approx_kl = 0, clip_fraction = 0, explained_variance = 0;
  int epochs_run = 0;
};

class Ppo {
 public:
  // The high level's update runs beside the low level's and the critic's
  // on up to 2 of `threads` (the same result on any number).
  Ppo(Policy policy, PpoConfig config, int threads = 1);
  ~Ppo();

  // One update on `rollout` whose learning rewards are `rewards` (T*B:
  // the task's, scaled, or a learned reward). `progress` in [0, 1) is the
  // fraction of training done, for the learning-rate schedule. Shuffles
  // with `generator`, or with LibTorch's default one when none is given.
  PpoStats update(const Rollout& rollout, const torch::Tensor& rewards,
                  double progress,
                  c10::optional<at::Generator> generator = c10::nullopt);

  const PpoConfig& config() const { return config_; }

  // The optimisers' states (moments and step counts), for resuming.
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

 private:
  struct Optimizers;
  Policy policy_;
  PpoConfig config_;
  std::unique_ptr<Optimizers> optimizers_;
  std::unique_ptr<ThreadPool> threads_;
};

}  // namespace hairl
