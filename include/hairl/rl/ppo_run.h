// What every training run on a task holds and keeps besides its algorithm's
// own parts: the environments, the policy, PPO and its reward scaler, their
// saved state, and periodic evaluation with the best policy's checkpoint
// (stable-baselines3's EvalCallback). Expert training and the imitation
// trainer are both built on it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "hairl/nn/policy.h"
#include "hairl/rl/evaluation.h"
#include "hairl/rl/ppo.h"
#include "hairl/sim/model.h"

namespace hairl {

class Collector;
class RewardScaler;
class Task;

// The random streams of a run seeded s: derive_seed(s, stream).
namespace seed_stream {
constexpr uint64_t kEnvironments = 1;
constexpr uint64_t kDemos = 2;  // which demo episodes, in which order
// Periodic evaluation, which picks the best checkpoint, and the final
// report, on seeds apart from each other's and from training's, so the
// checkpoint choice does not flatter the report.
constexpr uint64_t kSelection = 1000;
constexpr uint64_t kReport = 2000;
}  // namespace seed_stream

struct PpoRun {
  // Builds, in this order (the policy's initialisation draws from LibTorch's
  // default generator): the task, its model from `model_dir`, `ppo.envs`
  // environments seeded by the run's `seed` and stepped by `threads`, the
  // policy, PPO and the reward scaler.
  PpoRun(const std::string& task_name, const std::string& model_dir,
         uint64_t seed, int threads, const PolicyConfig& policy_config,
         const PpoConfig& ppo_config);
  ~PpoRun();

  // The policy, the optimisers, the environments and the reward scaler.
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

  std::string task_name;
  std::shared_ptr<const Task> task;
  ModelPtr model;
  std::unique_ptr<Collector> collector;
  Policy policy;
  std::unique_ptr<Ppo> ppo;
  std::unique_ptr<RewardScaler> scaler;
};

// Deterministic evaluations every `every` iterations and at the last, on
// the selection seeds of the run's `seed`; the best one's policy is saved to
// `best_path`.
class PeriodicEvaluation {
 public:
  PeriodicEvaluation(const PpoRun& run, uint64_t seed, int every, int episodes,
                     std::string best_path);
  bool due(int iteration, bool last) const {
    return iteration % every_ == 0 || last;
  }
  // Evaluates the run's policy; a mean above every earlier one's saves it.
  EpisodeStats evaluate(uint64_t env_steps);
  double best_return() const { return best_return_; }
  void restore_best_return(double best) { best_return_ = best; }

 private:
  const PpoRun& run_;
  uint64_t seed_;
  int every_, episodes_;
  std::string best_path_;
  double best_return_;
};

}  // namespace hairl
