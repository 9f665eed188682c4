// Learning a policy (and a reward) from demonstrations: H-AIRL and the
// paper's comparison set, one code path configured by `algo`.
//
// One iteration: roll the policy out; every few iterations label the demos
// with options (E-step, skipped for annotated demos) and train the
// discriminator on demos against rollouts (M-step); reward the rollout with
// the discriminator (AIRL: log D - log(1 - D); GAIL: -log(1 - D)) plus the
// directed-information bonus of the posterior, trained on the rollout's own
// options; two-level PPO. Behaviour cloning replaces all of that with
// maximum likelihood on the (labelled) demos; ppo and option_ppo keep the
// rollouts and PPO only, rewarded by a reward learned before.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hairl/il/demonstrations.h"
#include "hairl/il/progress.h"
#include "hairl/il/trainer_config.h"
#include "hairl/nn/policy.h"
#include "hairl/rl/evaluation.h"

namespace hairl {

class SliceDispatcher;

// The files of a run folder.
struct RunFiles {
  explicit RunFiles(std::string folder);
  std::string folder, state, policy, reward, best, metrics, curve, config,
      result;
};

class Trainer {
 public:
  // A fresh run in `output_dir` (created; an existing run there is refused:
  // resume it instead). Throws std::invalid_argument for demos that do not
  // fit the task or a bad configuration, CheckpointError for a learned
  // reward (`config.reward`) that cannot be read or does not fit. ppo and
  // option_ppo take no demos.
  Trainer(const TrainerConfig& config, const Demonstrations& demos,
          const std::string& model_dir, const std::string& output_dir);
  // Continues the run saved in `output_dir` from its last checkpoint.
  // Throws CheckpointError for a missing or damaged state file.
  static std::unique_ptr<Trainer> resume(const std::string& output_dir,
                                         const std::string& model_dir);
  ~Trainer();

  bool done() const;
  // Changes the run's iteration budget (a finished run can go on). Every
  // schedule over the run (the learning rates' linear decay, the log-std
  // bound's drop) is a fraction of the budget, so it stretches from here
  // on: the run is then not the one a fresh run of that budget would be.
  // Throws std::invalid_argument below the iterations already done.
  void set_iterations(int iterations);
  // Rollout slices go to `dispatcher` (rollout workers) before they run in
  // this process; null: all run here. The result is the same either way.
  void set_slice_dispatcher(SliceDispatcher* dispatcher);
  // One iteration; checkpoints when due and after the last iteration.
  TrainerProgress iterate();
  // Writes the state (resumable), the current policy, the learned reward
  // (the adversarial algos) and the curve.
  void checkpoint();

  const TrainerConfig& config() const;
  const RunFiles& files() const;
  int iteration() const;
  Policy policy() const;
  // The current policy on fresh evaluation seeds (apart from training's).
  EpisodeStats evaluate(int episodes, ActMode mode) const;
  // The final report, written to result.yaml with the run's figures: the
  // deterministic evaluation (the run's result) and, for an option policy,
  // the one with sampled options and mean actions beside it (empty for a
  // flat policy).
  struct Report {
    EpisodeStats deterministic;
    EpisodeStats sampled_options;
  };
  Report report(int episodes) const;
  // The options the current policy sees in `demos` (Viterbi), one label
  // per step of each episode. Throws std::invalid_argument for demos of
  // other sizes.
  std::vector<std::vector<int64_t>> infer_options(
      const Demonstrations& demos) const;
  double demo_return() const;  // NaN when the demos have no rewards
  // The demonstrations trained on (whole episodes up to demo_steps).
  size_t demo_episodes() const;
  int64_t demo_steps() const;
  double best_return() const;  // of the periodic evaluations

 private:
  struct State;
  explicit Trainer(std::unique_ptr<State> state);
  std::unique_ptr<State> s_;
};

// Trains until done or until `stop` is set (then checkpoints), calling
// `progress` after every iteration. A LibTorch error in an iteration comes
// out as std::runtime_error naming the iteration, without its backtrace.
void run_training(Trainer& trainer, const std::atomic<bool>& stop,
                  const std::function<void(const TrainerProgress&)>& progress);

}  // namespace hairl
