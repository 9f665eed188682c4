#include "hairl/rl/ppo_run.h"

#include <torch/torch.h>

#include <cmath>

#include "hairl/core/random.h"
#include "hairl/io/checkpoint.h"
#include "hairl/rl/collector.h"
#include "hairl/rl/reward_scaler.h"
#include "hairl/sim/task.h"

namespace hairl {

PpoRun::PpoRun(const std::string& task_name, const std::string& model_dir,
               uint64_t seed, int threads, const PolicyConfig& policy_config,
               const PpoConfig& ppo_config)
    : task_name(task_name) {
  task = make_task(task_name);
  model = load_model(model_dir + "/" + task->model_file());
  collector = std::make_unique<Collector>(
      model, task, ppo_config.envs, ppo_config.slice_envs,
      derive_seed(seed, seed_stream::kEnvironments), threads);
  policy = make_policy(collector->observation_size(), collector->action_size(),
                       policy_config);
  ppo = std::make_unique<Ppo>(policy, ppo_config, threads);
  scaler = std::make_unique<RewardScaler>(ppo_config.envs, ppo_config.gamma);
}

PpoRun::~PpoRun() = default;

void PpoRun::save(torch::serialize::OutputArchive& archive) const {
  torch::serialize::OutputArchive nets, optimizers, envs, rewards;
  policy->save(nets);
  archive.write("policy", nets);
  ppo->save(optimizers);
  archive.write("ppo", optimizers);
  collector->save(envs);
  archive.write("collector", envs);
  scaler->save(rewards);
  archive.write("reward_scaler", rewards);
}

void PpoRun::load(torch::serialize::InputArchive& archive) {
  torch::serialize::InputArchive nets, optimizers, envs, rewards;
  archive.read("policy", nets);
  policy->load(nets);
  archive.read("ppo", optimizers);
  ppo->load(optimizers);
  archive.read("collector", envs);
  collector->load(envs);
  archive.read("reward_scaler", rewards);
  scaler->load(rewards);
}

PeriodicEvaluation::PeriodicEvaluation(const PpoRun& run, uint64_t seed,
                                       int every, int episodes,
                                       std::string best_path)
    : run_(run),
      seed_(derive_seed(seed, seed_stream::kSelection)),
      every_(every),
      episodes_(episodes),
      best_path_(std::move(best_path)),
      best_return_(-INFINITY) {}

EpisodeStats PeriodicEvaluation::evaluate(uint64_t env_steps) {
  const EpisodeStats eval =
      evaluate_policy(*run_.policy, run_.model, run_.task, episodes_, seed_,
                      ActMode::kDeterministic);
  if (eval.mean() > best_return_) {
    best_return_ = eval.mean();
    save_policy(best_path_, run_.task_name, *run_.policy, env_steps);
  }
  return eval;
}

}  // namespace hairl
