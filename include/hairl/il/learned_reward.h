// A run's learned reward (io/reward_checkpoint.h) put to use: the reward of
// rollout steps, for PPO on a reward learned before (algo ppo and
// option_ppo), and of demo steps, for scoring demos (hairl_reward eval).
// It sees observations through its own normaliser, as f saw them when it
// was trained, whatever the normaliser of the policy being trained.
#pragma once

#include <torch/types.h>

#include <cmath>
#include <string>
#include <vector>

#include "hairl/il/demonstrations.h"
#include "hairl/io/reward_checkpoint.h"

namespace hairl {

class ControlLimits;
struct Rollout;

class LearnedReward {
 public:
  // `with_potential`: a shaped reward (discriminator.shaped) pays a rollout
  // step the form of its whole f = g + gamma h(S') - h(S), the potential h
  // saved with g, rather than of g alone (TrainerConfig::reward_potential);
  // std::logic_error for a reward without one.
  explicit LearnedReward(RewardCheckpoint checkpoint,
                         bool with_potential = false);

  const RewardCheckpoint& checkpoint() const { return checkpoint_; }
  // Throws CheckpointError naming the reward (`name`) unless it is for
  // `task` (or a task of the same base: sim/task.h) with these sizes and
  // fits the policy: a reward over N options
  // needs an option policy of N options; a flat one fits any policy.
  void check_compatible(const std::string& name, const std::string& task,
                        int observation_size, int action_size,
                        bool option_policy, int options) const;

  // The reward of each step, (T): raw observations (T, D), the previous
  // and current options (T, long; ignored by a flat reward) and the
  // executed actions (T, A).
  torch::Tensor step_rewards(const torch::Tensor& raw_observations,
                             const torch::Tensor& prev_options,
                             const torch::Tensor& options,
                             const torch::Tensor& executed) const;
  // The absorbing state's reward, a 0-d tensor: 0 when it was not learned.
  torch::Tensor absorbing_reward() const;
  // step_rewards of a rollout whose executed actions are `executed` (with
  // the potential's gamma h(S') - h(S) inside the form where it is used),
  // with the absorbing state's value added at terminations (with_absorbing).
  torch::Tensor rewards(const Rollout& rollout, const torch::Tensor& executed,
                        double gamma) const;

 private:
  // f (g, when shaped) of normalised observations, without gradients.
  torch::Tensor f_of(const torch::Tensor& normalized,
                     const torch::Tensor& prev_options,
                     const torch::Tensor& options,
                     const torch::Tensor& executed) const;

  RewardCheckpoint checkpoint_;
  bool with_potential_;
};

// One demo episode as a learned reward sees it.
struct EpisodeScore {
  std::string source;  // "file.bag#episode 3"
  int length = 0;
  // The learned reward's sum over the steps (the absorbing state's after a
  // termination left out: undiscounted it has no sum).
  double learned_return = 0;
  double true_return = NAN;  // the bag's rewards' sum; NaN without them
  bool options_from_labels = false;
};

// Every episode of `demos` under `reward`, its actions clipped by `limits`
// as executed. A reward over options takes an episode's labels, or, for an
// unlabelled one, the options `labeller` decodes (Viterbi); throws
// std::invalid_argument naming the episode when it has neither, or when
// the demos' task or sizes differ from the reward's.
std::vector<EpisodeScore> score_episodes(const LearnedReward& reward,
                                         const Demonstrations& demos,
                                         const ControlLimits& limits,
                                         PolicyImpl* labeller);

// Spearman's rank correlation of `a` and `b` (ties take their mean rank);
// NaN for fewer than 2 pairs, a NaN among them or a constant side. Throws
// std::invalid_argument for sides of different lengths.
double rank_correlation(const std::vector<double>& a,
                        const std::vector<double>& b);

// A step's reward of form `form` for f.
torch::Tensor reward_of_f(RewardForm form, const torch::Tensor& f);

// `rewards` with, at each terminal step, the value of the absorbing state
// that follows (DAC): its reward `absorbing` (0-d) forever after,
// discounted by `gamma`.
torch::Tensor with_absorbing(const torch::Tensor& rewards,
                             const torch::Tensor& terminated, double gamma,
                             const torch::Tensor& absorbing);

}  // namespace hairl
