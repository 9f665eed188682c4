// The trainer's parts (private to src/il): built from the configuration by
// trainer.cpp, saved and restored by trainer_state.cpp.
#pragma once

#include <torch/torch.h>

#include <functional>
#include <memory>
#include <string>

#include "hairl/core/thread_pool.h"
#include "hairl/il/adversarial_reward.h"
#include "hairl/il/behaviour_cloning.h"
#include "hairl/il/demo_batch.h"
#include "hairl/il/learned_reward.h"
#include "hairl/il/trainer.h"
#include "hairl/io/run_record.h"
#include "hairl/nn/posterior.h"
#include "hairl/rl/collector.h"
#include "hairl/rl/ppo_run.h"

namespace hairl {

// state.pt's kind and format version (io/checked_file.h).
constexpr const char* kTrainerStateKind = "trainer";
constexpr uint32_t kTrainerStateVersion = 2;

// How the demos get their options in one round: the E-step's two ways, and
// the nearest option mean of the first rounds of hard EM (il/estep.h).
enum class DemoLabeling { kNearestMean, kViterbi, kPosterior };

struct Trainer::State {
  TrainerConfig config;
  Algorithm algo;
  RunFiles files{""};
  std::string model_dir;
  std::unique_ptr<PpoRun> run;
  std::unique_ptr<ControlLimits> limits;  // the control range
  // The adversarial algos' reward; null for the others.
  std::unique_ptr<AdversarialReward> reward;
  // ppo's and option_ppo's reward (TrainerConfig::reward), and its file's
  // bytes, kept in the state so that a resume needs no file beside it.
  std::unique_ptr<LearnedReward> given_reward;
  std::string given_reward_bytes;
  // bc and hbc, and the adversarial algos' interleaved cloning.
  std::unique_ptr<BehaviourCloning> cloning;
  Posterior posterior{nullptr};
  std::unique_ptr<torch::optim::Adam> posterior_optimizer;
  // Every draw of the run after build() (rollouts, shuffles, the posterior
  // E-step): a generator of its own, so that other users of LibTorch's
  // default one in the process (trainer_node's ~evaluate building a policy)
  // leave the run unchanged. build() starts it where the default generator,
  // seeded by the run's seed, stands after the networks' initialisation.
  at::Generator generator;
  std::unique_ptr<PeriodicEvaluation> evaluation;
  std::unique_ptr<RunRecord> record;  // metrics.csv, curve.png, result.yaml
  DemoBatch demos;                    // the training demos
  // Updates that share no parameter, side by side (PPO and the posterior).
  std::unique_ptr<ThreadPool> update_threads;

  int iteration = 0;
  uint64_t env_steps = 0;
  double seconds = 0;  // summed over the run's resumes

  Policy& policy() { return run->policy; }
  const Policy& policy() const { return run->policy; }
  int options() const { return run->policy->num_options(); }
  // The E-step's posterior labels demos, which ppo and option_ppo have none of.
  bool trains_posterior() const {
    return algo.hierarchical && algo.imitation != Imitation::kNone &&
           (algo.directed_info || config.e_step == EStep::kPosterior);
  }

  // Everything but the demos, the given reward and the step counters, from
  // the configuration.
  void build();
  // The given reward from a reward file's bytes (`name` for messages);
  // throws CheckpointError for a damaged one or one that does not fit.
  void set_given_reward(std::string bytes, const std::string& name);
  torch::Tensor demo_options(const torch::Tensor& normalized,
                             DemoLabeling labeling, TrainerProgress& p);
  // `epochs` of behaviour cloning by `cloning` on the demos labelled by
  // `labeling` (see BehaviourCloning::fit).
  void clone_demos(BehaviourCloning& cloning, int epochs, DemoLabeling labeling,
                   bool fit_std, TrainerProgress& p);
  // The warm start: the demos' statistics into the normaliser, then
  // bc_pretrain_epochs of behaviour cloning (EM with Viterbi for options).
  void warm_start(TrainerProgress& p);
  // Whether the warm start runs before the iteration after `done` ones.
  bool warm_start_due(int done) const {
    return reward && config.bc_pretrain_epochs > 0 &&
           config.bc_pretrain_after == done;
  }
  // The posterior's bonus log P(Z | ...) of the rollout's options, and its
  // update on them to run after (beside PPO's: they share no parameter and
  // the posterior draws nothing). The update reads `rollout` and writes
  // p's posterior fields.
  struct PosteriorStep {
    torch::Tensor bonus;
    std::function<void()> update;
  };
  PosteriorStep posterior_step(const Rollout& rollout, TrainerProgress& p);

  // trainer_state.cpp:
  void save_state() const;
  void load_state(torch::serialize::InputArchive& archive);
  // Throws std::runtime_error naming the network an update left with a
  // non-finite parameter, before anything of it is saved: state.pt keeps
  // the last good checkpoint.
  void check_finite() const;
};

}  // namespace hairl
