// On-policy rollouts of a policy on a batch of environments: the experience
// PPO learns from. The batch is cut into fixed slices (RolloutSlice) that a
// pool of threads rolls out side by side, each with batched inference over
// its environments.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hairl/core/thread_pool.h"
#include "hairl/nn/policy.h"
#include "hairl/rl/control_limits.h"
#include "hairl/rl/rollout.h"
#include "hairl/rl/rollout_slice.h"
#include "hairl/rl/slice_job.h"

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

namespace hairl {

class Collector {
 public:
  // `envs` environments in slices of `slice_envs` (the last one may be
  // smaller), rolled out by `threads` threads. Results depend on the
  // slicing, never on the thread count. Throws std::invalid_argument for
  // fewer than one environment or environment per slice.
  Collector(ModelPtr model, std::shared_ptr<const Task> task, int envs,
            int slice_envs, uint64_t seed, int threads = 1);

  // Runs `steps` steps in every environment, sampling from `policy`, whose
  // observation statistics stay as they were for the whole rollout; with
  // `update_normalizer` they absorb the rollout's observations afterwards.
  // With `clip_actions` the environments receive actions clipped to the
  // actuators' control range (the rollout keeps the sampled ones, whose
  // log-probabilities PPO needs). The first `argmax_option_envs`
  // environments take the argmax option with a sampled action
  // (ActMode::kArgmaxOptions), the others sample both.
  Rollout collect(PolicyImpl& policy, int steps, bool update_normalizer,
                  bool clip_actions, int argmax_option_envs = 0);

  // Everything a resumed run needs to go on bit for bit: each slice's
  // environments, random stream, previous options and running episode
  // returns. load() throws std::invalid_argument for a state that does not
  // fit (another number of environments or slicing); the collector is then
  // left part loaded, for the caller to discard.
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

  // Slices go to `dispatcher` first (rollout workers) and run here when it
  // returns nothing for them: the rollout is the same either way. Null (the
  // default): every slice runs here. The dispatcher must outlive its use.
  void set_dispatcher(SliceDispatcher* dispatcher) { dispatcher_ = dispatcher; }

  int envs() const { return envs_; }
  int slices() const { return static_cast<int>(slices_.size()); }
  int observation_size() const { return slices_.front()->observation_size(); }
  int action_size() const { return slices_.front()->action_size(); }

 private:
  // The slices `dispatcher_` ran; the others' indices go to `local`.
  std::vector<SliceRollout> dispatch(PolicyImpl& policy, int steps,
                                     bool clip_actions, int argmax_option_envs,
                                     std::vector<int>* local);
  int argmax_envs(const RolloutSlice& slice, int argmax_option_envs) const;

  std::string task_name_;
  int envs_;
  std::vector<std::unique_ptr<RolloutSlice>> slices_;
  ThreadPool pool_;
  SliceDispatcher* dispatcher_ = nullptr;
};

}  // namespace hairl
