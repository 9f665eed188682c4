// Training an expert: PPO on a task's true reward, evaluated as it goes, the
// best evaluated policy checkpointed.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "hairl/core/config.h"
#include "hairl/nn/policy.h"
#include "hairl/rl/evaluation.h"
#include "hairl/rl/ppo.h"

namespace hairl {

struct ExpertConfig {
  std::string task = "hopper";
  uint64_t seed = 0;
  uint64_t total_steps = 3000000;
  int eval_every = 10;     // iterations between evaluations
  int eval_episodes = 10;  // deterministic episodes per evaluation
  ThreadCount
      threads;  // rollout slice threads (nn/threads.h); auto: every core
  PolicyConfig policy;
  PpoConfig ppo;

  ExpertConfig() { policy.kind = PolicyKind::kFlat; }
  template <class V>
  void visit(V& v) {
    v("task", task);
    v("seed", seed);
    v("total_steps", total_steps);
    v("eval_every", eval_every);
    v("eval_episodes", eval_episodes);
    v("threads", threads);
  }
  void validate() const;
};

// Reads the top-level keys and the `policy` and `ppo` sections.
ExpertConfig read_expert_config(const Config& config);

struct ExpertProgress {
  int iteration = 0, iterations = 0;
  uint64_t env_steps = 0;
  double seconds = 0, steps_per_second = 0;
  double train_return =
      0;  // mean of the episodes ended this iteration (NaN: none)
  bool evaluated = false;
  double eval_return = 0, eval_std = 0, best_return = 0;
  PpoStats ppo;
};

struct ExpertResult {
  std::string checkpoint;   // the best evaluated policy
  EpisodeStats final_eval;  // that policy on fresh evaluation seeds
  uint64_t env_steps = 0;
  double seconds = 0;
};

// Writes output_dir/expert.pt (best), output_dir/last.pt, metrics.csv,
// curve.png (at every evaluation) and, at the end, result.yaml (the best
// checkpoint on fresh episodes): io/run_record.h.
ExpertResult train_expert(
    const ExpertConfig& config, const std::string& model_dir,
    const std::string& output_dir,
    const std::function<void(const ExpertProgress&)>& progress);

}  // namespace hairl
