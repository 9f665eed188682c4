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
  const ControlRange range = control_range(*model);
  Env env(model, std::move(task), seed);
  EpisodeStats stats;
  for (int e = 0; e < episodes; ++e) {
    const Eigen::VectorXd& obs = env.reset(derive_seed(seed, e));
    torch::Tensor prev =
        torch::full({1}, policy.initial_option(), torch::kLong);
    double total = 0.0;
    int length = 0;
    Eigen::VectorXd action(env.action_size());
    while (true) {
      const torch::Tensor raw = torch::from_blob(
          const_cast<double*>(obs.data()), {1, obs.size()}, torch::kDouble);
      const PolicyAction a =
          act(policy, policy.normalize(raw), prev, deterministic);
      const torch::Tensor chosen = a.action.to(torch::kDouble).contiguous();
      for (int i = 0; i < action.size(); ++i) {
        action[i] = std::clamp(chosen.data_ptr<double>()[i], range.low[i],
                               range.high[i]);
      }
      const EnvStep step = env.step(action);
      total += step.reward;
      ++length;
      prev = a.option;
      if (step.done()) break;
    }
    stats.returns.push_back(total);
    stats.lengths.push_back(length);
  }
  return stats;
}

}  // namespace hairl
