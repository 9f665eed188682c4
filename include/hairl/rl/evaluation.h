// Evaluation episodes of a policy on the task's true reward.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hairl/il/demonstrations.h"
#include "hairl/nn/policy.h"
#include "hairl/sim/env.h"

namespace hairl {

struct EpisodeStats {
  std::vector<double> returns;
  std::vector<int> lengths;
  std::vector<bool> successes;  // the episode reached the task's goal
  // The policy's options against the task's stages (Task::stage) over every
  // step, under the best many-to-one mapping (label_agreement.h); NaN for a
  // task without stages or a policy with one option.
  double option_agreement = NAN;
  double mean() const;
  double success_rate() const;  // the fraction of successes
  double std() const;           // population standard deviation
  double min() const;
  double max() const;
};

// The most episodes one evaluation runs: they run side by side, each in an
// environment of its own.
constexpr int kMaxEvaluationEpisodes = 10000;

// Runs `episodes` whole episodes side by side; episode i starts from Env
// seed derive_seed(seed, i), so a result is reproducible and independent of
// the training environments. Whatever `mode` samples is drawn from a
// generator of its own, seeded by `seed` (a training run's random stream is
// left alone). Actions are clipped to the
// control range, as in training. With `record`, the episodes (observations,
// the actions sent, options, rewards) are appended to it. `observe` sees
// episode e's environment after its reset (option -1, reward 0) and after
// each step (the option that chose the action, -1 for a flat policy; the
// reward). Throws
// std::invalid_argument for `episodes` outside 1..kMaxEvaluationEpisodes.
using EpisodeObserver =
    std::function<void(int episode, const Env& env, int option, double reward)>;
EpisodeStats evaluate_policy(PolicyImpl& policy, ModelPtr model,
                             std::shared_ptr<const Task> task, int64_t episodes,
                             uint64_t seed, ActMode mode,
                             std::vector<DemoEpisode>* record = nullptr,
                             const EpisodeObserver& observe = {});

// A policy file evaluated on the task it was trained for, or on another of
// the same base task (its variants' changed dynamics).
struct CheckpointEvaluation {
  EpisodeStats stats;
  Demonstrations episodes;    // filled when asked to record
  double control_period = 0;  // seconds per step (for a bag of `episodes`)
  bool has_goal = false;      // the task reports successes (Task::has_goal)
};
// Loads the policy at `path` and its task's model from `model_dir`, then
// runs evaluate_policy on one compute thread (set_compute_threads(1): the
// same result whatever the machine's cores), on `task_name` (empty: the
// checkpoint's task). Throws CheckpointError for a bad file or one that
// does not fit the task.
CheckpointEvaluation evaluate_checkpoint(const std::string& path,
                                         const std::string& model_dir,
                                         int64_t episodes, uint64_t seed,
                                         ActMode mode, bool record,
                                         const EpisodeObserver& observe = {},
                                         const std::string& task_name = "");

}  // namespace hairl
