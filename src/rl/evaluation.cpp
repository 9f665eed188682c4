#include "hairl/rl/evaluation.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <numeric>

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

double EpisodeStats::min() const {
  return returns.empty() ? 0.0
                         : *std::min_element(returns.begin(), returns.end());
}

double EpisodeStats::max() const {
  return returns.empty() ? 0.0
                         : *std::max_element(returns.begin(), returns.end());
}

EpisodeStats evaluate_policy(PolicyImpl& policy, ModelPtr model,
                             std::shared_ptr<const Task> task, int episodes,
                             uint64_t seed, bool deterministic) {
  // All episodes at once, one batched policy call per step.
  const ControlRange range = control_range(*model);
  std::vector<std::unique_ptr<Env>> envs;
  for (int e = 0; e < episodes; ++e) {
    envs.push_back(std::make_unique<Env>(model, task, seed));
    envs.back()->reset(derive_seed(seed, e));
  }
  const int obs_size = envs.front()->observation_size();
  const int act_size = envs.front()->action_size();
  EpisodeStats stats;
  stats.returns.assign(episodes, 0.0);
  stats.lengths.assign(episodes, 0);
  std::vector<int> running(episodes);
  std::iota(running.begin(), running.end(), 0);
  torch::Tensor prev =
      torch::full({episodes}, policy.initial_option(), torch::kLong);
  while (!running.empty()) {
    const int64_t rows = static_cast<int64_t>(running.size());
    torch::Tensor raw = torch::empty({rows, obs_size}, torch::kDouble);
    for (int64_t r = 0; r < rows; ++r) {
      std::copy_n(envs[running[r]]->observation().data(), obs_size,
                  raw.data_ptr<double>() + r * obs_size);
    }
    const PolicyAction a =
        act(policy, policy.normalize(raw), prev, deterministic);
    const torch::Tensor chosen = a.action.to(torch::kDouble).contiguous();
    std::vector<int> still;
    std::vector<int64_t> kept;
    Eigen::VectorXd action(act_size);
    for (int64_t r = 0; r < rows; ++r) {
      for (int i = 0; i < act_size; ++i) {
        action[i] = std::clamp(chosen.data_ptr<double>()[r * act_size + i],
                               range.low[i], range.high[i]);
      }
      const int e = running[r];
      const EnvStep step = envs[e]->step(action);
      stats.returns[e] += step.reward;
      ++stats.lengths[e];
      if (!step.done()) {
        still.push_back(e);
        kept.push_back(r);
      }
    }
    prev = a.option.index_select(0, torch::tensor(kept, torch::kLong));
    running.swap(still);
  }
  return stats;
}

}  // namespace hairl
