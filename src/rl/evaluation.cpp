#include "hairl/rl/evaluation.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "hairl/il/label_agreement.h"
#include "hairl/io/checkpoint.h"
#include "hairl/nn/threads.h"
#include "hairl/sim/model.h"
#include "hairl/sim/task.h"

namespace hairl {

double EpisodeStats::mean() const {
  if (returns.empty()) return 0.0;
  return std::accumulate(returns.begin(), returns.end(), 0.0) / returns.size();
}

double EpisodeStats::std() const {
  if (returns.empty()) return 0.0;
  const double m = mean();
  double sum = 0.0;
  for (double r : returns) sum += (r - m) * (r - m);
  return std::sqrt(sum / returns.size());
}

double EpisodeStats::success_rate() const {
  if (successes.empty()) return 0.0;
  return static_cast<double>(
             std::count(successes.begin(), successes.end(), true)) /
         successes.size();
}

double EpisodeStats::min() const {
  return returns.empty() ? 0.0
                         : *std::min_element(returns.begin(), returns.end());
}

double EpisodeStats::max() const {
  return returns.empty() ? 0.0
                         : *std::max_element(returns.begin(), returns.end());
}

EpisodeStats evaluate_policy(PolicyImpl& policy, ModelPtr model,
                             std::shared_ptr<const Task> task, int64_t episodes,
                             uint64_t seed, ActMode mode,
                             std::vector<DemoEpisode>* record,
                             const EpisodeObserver& observe) {
  if (episodes < 1 || episodes > kMaxEvaluationEpisodes) {
    throw std::invalid_argument("episodes is " + std::to_string(episodes) +
                                "; expected 1 to " +
                                std::to_string(kMaxEvaluationEpisodes));
  }
  // All episodes at once, one batched policy call per step.
  const ControlRange range = control_range(*model);
  std::vector<std::unique_ptr<Env>> envs;
  for (int e = 0; e < episodes; ++e) {
    envs.push_back(std::make_unique<Env>(model, task, seed));
    envs.back()->reset(derive_seed(seed, e));
    if (observe) observe(e, *envs.back(), -1, 0.0);
  }
  const int obs_size = envs.front()->observation_size();
  const int act_size = envs.front()->action_size();
  EpisodeStats stats;
  stats.returns.assign(episodes, 0.0);
  stats.lengths.assign(episodes, 0);
  stats.successes.assign(episodes, false);
  std::vector<int> running(episodes);
  std::iota(running.begin(), running.end(), 0);
  torch::Tensor prev =
      torch::full({episodes}, policy.initial_option(), torch::kLong);
  at::Generator generator = at::make_generator<at::CPUGeneratorImpl>(seed);
  // Recorded rows, per episode.
  std::vector<std::vector<Eigen::VectorXd>> seen(record ? episodes : 0),
      sent(record ? episodes : 0);
  std::vector<std::vector<int>> chosen_options(record ? episodes : 0);
  std::vector<std::vector<double>> rewards(record ? episodes : 0);
  std::vector<bool> terminated(episodes, false);
  // Each step's option and the task's stage, when there are both.
  const bool scores_options = task->stages() > 0 && policy.num_options() > 1;
  std::vector<int> stage(episodes, -1);
  std::vector<int64_t> step_options, step_stages;
  while (!running.empty()) {
    const int64_t rows = static_cast<int64_t>(running.size());
    torch::Tensor raw = torch::empty({rows, obs_size}, torch::kDouble);
    for (int64_t r = 0; r < rows; ++r) {
      std::copy_n(envs[running[r]]->observation().data(), obs_size,
                  raw.data_ptr<double>() + r * obs_size);
    }
    PolicyAction a =
        act(policy, policy.normalize(raw), prev, mode, -1, generator);
    const torch::Tensor chosen = a.action.to(torch::kDouble).contiguous();
    a.option = a.option.contiguous();
    std::vector<int> still;
    std::vector<int64_t> kept;
    Eigen::VectorXd action(act_size);
    for (int64_t r = 0; r < rows; ++r) {
      for (int i = 0; i < act_size; ++i) {
        action[i] = std::clamp(chosen.data_ptr<double>()[r * act_size + i],
                               range.low[i], range.high[i]);
      }
      const int e = running[r];
      if (scores_options) {
        stage[e] = task->stage(envs[e]->observation().data(), stage[e]);
        step_stages.push_back(stage[e]);
        step_options.push_back(a.option.data_ptr<int64_t>()[r]);
      }
      if (record) {
        seen[e].push_back(envs[e]->observation());
        sent[e].push_back(action);
        chosen_options[e].push_back(
            static_cast<int>(a.option[r].item<int64_t>()));
      }
      const EnvStep step = envs[e]->step(action);
      if (observe) {
        const int option =
            policy.num_options() > 1
                ? static_cast<int>(a.option.data_ptr<int64_t>()[r])
                : -1;
        observe(e, *envs[e], option, step.reward);
      }
      if (record) rewards[e].push_back(step.reward);
      terminated[e] = step.terminated;
      stats.returns[e] += step.reward;
      if (step.success) stats.successes[e] = true;
      ++stats.lengths[e];
      if (!step.done()) {
        still.push_back(e);
        kept.push_back(r);
      }
    }
    prev = a.option.index_select(0, torch::tensor(kept, torch::kLong));
    running.swap(still);
  }
  if (scores_options) {
    stats.option_agreement =
        many_to_one_agreement(step_options, step_stages, policy.num_options());
  }
  for (int e = 0; record && e < episodes; ++e) {
    DemoEpisode episode;
    const int length = stats.lengths[e];
    episode.observations.resize(length, obs_size);
    episode.actions.resize(length, act_size);
    episode.rewards.resize(length);
    for (int t = 0; t < length; ++t) {
      episode.observations.row(t) = seen[e][t];
      episode.actions.row(t) = sent[e][t];
      episode.rewards[t] = rewards[e][t];
    }
    episode.options = chosen_options[e];
    episode.terminated = terminated[e];
    episode.source = "evaluation episode " + std::to_string(e);
    record->push_back(std::move(episode));
  }
  return stats;
}

CheckpointEvaluation evaluate_checkpoint(const std::string& path,
                                         const std::string& model_dir,
                                         int64_t episodes, uint64_t seed,
                                         ActMode mode, bool record,
                                         const EpisodeObserver& observe,
                                         const std::string& task_name) {
  // A threaded forward pass of the batch of episodes changes the last bits
  // of actions (AntPush's expert, 100 episodes: 111.8 at one thread, 107.3
  // at two), so a seed would no longer fix the result: see nn/threads.h.
  set_compute_threads(1);
  const PolicyCheckpoint checkpoint = load_policy(path);
  const std::string on = task_name.empty() ? checkpoint.task : task_name;
  std::shared_ptr<const Task> task = make_task(on);
  ModelPtr model = load_model(model_dir + "/" + task->model_file());
  check_compatible(checkpoint, path, on, task->observation_size(*model),
                   model->nu);
  CheckpointEvaluation result;
  result.control_period = model->opt.timestep * task->frame_skip();
  result.has_goal = task->has_goal();
  result.episodes.task = on;
  result.episodes.observation_size = checkpoint.policy->observation_size();
  result.episodes.action_size = checkpoint.policy->action_size();
  result.stats =
      evaluate_policy(*checkpoint.policy, model, task, episodes, seed, mode,
                      record ? &result.episodes.episodes : nullptr, observe);
  return result;
}

}  // namespace hairl
