#include "hairl/rl/expert_training.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "hairl/io/checkpoint.h"
#include "hairl/io/metrics.h"
#include "hairl/nn/threads.h"
#include "hairl/rl/collector.h"
#include "hairl/rl/reward_scaler.h"

namespace hairl {

namespace {
// Evaluation seeds apart from the training environments' and from the
// final report's, so the checkpoint choice does not flatter the report.
constexpr uint64_t kSelectionSeedStream = 1000;
constexpr uint64_t kReportSeedStream = 2000;
}  // namespace

void ExpertConfig::validate() const {
  if (total_steps == 0 || eval_every < 1 || eval_episodes < 1 || threads < 1) {
    throw std::invalid_argument(
        "expert config: total_steps, eval_every, eval_episodes and threads "
        "must be positive");
  }
  make_task(task);  // throws for an unknown task
}

ExpertConfig read_expert_config(const Config& config) {
  ExpertConfig expert;
  std::vector<std::string> known = {"policy", "ppo"};
  detail::KeyCollector keys;
  expert.visit(keys);
  known.insert(known.end(), keys.keys.begin(), keys.keys.end());
  config.check_keys(known);
  detail::ConfigReader reader{config};
  expert.visit(reader);
  expert.validate();
  read_config(config.section("policy"), expert.policy);
  read_config(config.section("ppo"), expert.ppo);
  return expert;
}

ExpertResult train_expert(
    const ExpertConfig& config, const std::string& model_dir,
    const std::string& output_dir,
    const std::function<void(const ExpertProgress&)>& progress) {
  set_compute_threads(config.threads);
  torch::manual_seed(config.seed);
  std::filesystem::create_directories(output_dir);

  std::shared_ptr<const Task> task = make_task(config.task);
  ModelPtr model = load_model(model_dir + "/" + task->model_file());
  const PpoConfig& ppo_config = config.ppo;
  Collector collector(model, task, ppo_config.envs,
                      derive_seed(config.seed, 1));
  Policy policy = make_policy(collector.observation_size(),
                              collector.action_size(), config.policy);
  Ppo ppo(policy, ppo_config);
  RewardScaler scaler(ppo_config.envs, ppo_config.gamma);
  CsvLog log(
      output_dir + "/metrics.csv",
      {"iteration", "env_steps", "seconds", "steps_per_second", "train_return",
       "eval_return", "eval_std", "loss_low", "loss_value", "entropy_low",
       "approx_kl", "clip_fraction", "explained_variance"});

  const uint64_t per_iteration =
      static_cast<uint64_t>(ppo_config.envs) * ppo_config.steps;
  const int iterations = static_cast<int>(
      (config.total_steps + per_iteration - 1) / per_iteration);
  const std::string best_path = output_dir + "/expert.pt";
  const auto start = std::chrono::steady_clock::now();
  ExpertProgress p;
  p.iterations = iterations;
  p.best_return = -INFINITY;
  for (int it = 0; it < iterations; ++it) {
    const Rollout rollout = collector.collect(*policy, ppo_config.steps,
                                              ppo_config.normalize_observations,
                                              ppo_config.clip_actions);
    const torch::Tensor rewards =
        ppo_config.normalize_rewards
            ? scaler.scale(rollout.env_rewards,
                           rollout.terminated.logical_or(rollout.truncated),
                           rollout.steps)
            : rollout.env_rewards;
    p.ppo = ppo.update(rollout, rewards, static_cast<double>(it) / iterations);

    p.iteration = it + 1;
    p.env_steps = p.iteration * per_iteration;
    p.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    p.steps_per_second = p.env_steps / p.seconds;
    if (!rollout.episode_returns.empty()) {
      p.train_return = std::accumulate(rollout.episode_returns.begin(),
                                       rollout.episode_returns.end(), 0.0) /
                       rollout.episode_returns.size();
    }
    p.evaluated =
        p.iteration % config.eval_every == 0 || p.iteration == iterations;
    if (p.evaluated) {
      const EpisodeStats eval =
          evaluate_policy(*policy, model, task, config.eval_episodes,
                          derive_seed(config.seed, kSelectionSeedStream),
                          ActMode::kDeterministic);
      p.eval_return = eval.mean();
      p.eval_std = eval.std();
      if (p.eval_return > p.best_return) {
        p.best_return = p.eval_return;
        save_policy(best_path, config.task, *policy, p.env_steps);
      }
    }
    log.row({double(p.iteration), double(p.env_steps), p.seconds,
             p.steps_per_second, p.train_return,
             p.evaluated ? p.eval_return : NAN, p.evaluated ? p.eval_std : NAN,
             p.ppo.loss_low, p.ppo.loss_value, p.ppo.entropy_low,
             p.ppo.approx_kl, p.ppo.clip_fraction, p.ppo.explained_variance});
    if (progress) progress(p);
  }
  save_policy(output_dir + "/last.pt", config.task, *policy, p.env_steps);

  ExpertResult result;
  result.checkpoint = best_path;
  result.env_steps = p.env_steps;
  result.seconds = p.seconds;
  PolicyCheckpoint best = load_policy(best_path);
  result.final_eval = evaluate_policy(
      *best.policy, model, task, config.eval_episodes,
      derive_seed(config.seed, kReportSeedStream), ActMode::kDeterministic);
  return result;
}

}  // namespace hairl
