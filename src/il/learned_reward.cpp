#include "hairl/il/learned_reward.h"

#include <torch/torch.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "hairl/il/demo_batch.h"
#include "hairl/il/estep.h"
#include "hairl/il/successors.h"
#include "hairl/rl/control_limits.h"
#include "hairl/rl/rollout.h"
#include "hairl/rl/segments.h"
#include "hairl/sim/task.h"

namespace hairl {

LearnedReward::LearnedReward(RewardCheckpoint checkpoint, bool with_potential)
    : checkpoint_(std::move(checkpoint)), with_potential_(with_potential) {
  if (with_potential_ && !checkpoint_.discriminator->config().shaped) {
    throw std::logic_error(
        "LearnedReward: a potential asked of a reward learned without one");
  }
}

void LearnedReward::check_compatible(const std::string& name,
                                     const std::string& task,
                                     int observation_size, int action_size,
                                     bool option_policy, int options) const {
  const RewardCheckpoint& r = checkpoint_;
  if (!same_base_task(r.task, task) || r.observation_size != observation_size ||
      r.action_size != action_size) {
    throw CheckpointError(
        "reward '" + name + "' is for " +
        task_with_sizes(r.task, r.observation_size, r.action_size) +
        "; expected " + task_with_sizes(task, observation_size, action_size));
  }
  if (r.options() > 0 && (!option_policy || options != r.options())) {
    throw CheckpointError(
        "reward '" + name + "' is defined over " + std::to_string(r.options()) +
        " options (f(S, Z, Z', A), learned by " + r.algo + "); expected " +
        (option_policy ? "a policy of " + std::to_string(options) + " options"
                       : std::string("a flat policy")) +
        ": train it with algo option_ppo and policy.options " +
        std::to_string(r.options()));
  }
}

torch::Tensor LearnedReward::f_of(const torch::Tensor& normalized,
                                  const torch::Tensor& prev_options,
                                  const torch::Tensor& options,
                                  const torch::Tensor& executed) const {
  torch::NoGradGuard no_grad;
  Discriminator discriminator = checkpoint_.discriminator;  // shares it
  return discriminator->forward(normalized, prev_options, options, executed);
}

torch::Tensor LearnedReward::step_rewards(const torch::Tensor& raw_observations,
                                          const torch::Tensor& prev_options,
                                          const torch::Tensor& options,
                                          const torch::Tensor& executed) const {
  return reward_of_f(checkpoint_.form,
                     f_of(checkpoint_.normalizer.normalize(raw_observations),
                          prev_options, options, executed));
}

torch::Tensor LearnedReward::absorbing_reward() const {
  torch::NoGradGuard no_grad;
  if (!checkpoint_.absorbing) return torch::zeros({});
  return reward_of_f(checkpoint_.form, checkpoint_.discriminator->absorbing());
}

torch::Tensor LearnedReward::rewards(const Rollout& rollout,
                                     const torch::Tensor& executed,
                                     double gamma) const {
  const ObservationNormalizer& normalizer = checkpoint_.normalizer;
  const torch::Tensor normalized =
      normalizer.normalize(rollout.raw_observations);
  torch::Tensor f =
      f_of(normalized, rollout.prev_options, rollout.options, executed);
  if (with_potential_) {
    torch::NoGradGuard no_grad;
    Discriminator discriminator = checkpoint_.discriminator;  // shares it
    const Successors next = raw_rollout_successors(rollout);
    f = f + discriminator->shaping(normalized,
                                   normalizer.normalize(next.observations),
                                   next.ended, gamma);
  }
  const torch::Tensor steps = reward_of_f(checkpoint_.form, f);
  if (!checkpoint_.absorbing) return steps;
  return with_absorbing(steps, rollout.terminated, gamma, absorbing_reward());
}

std::vector<EpisodeScore> score_episodes(const LearnedReward& reward,
                                         const Demonstrations& demos,
                                         const ControlLimits& limits,
                                         PolicyImpl* labeller) {
  const RewardCheckpoint& r = reward.checkpoint();
  if (!same_base_task(demos.task, r.task) ||
      demos.observation_size != r.observation_size ||
      demos.action_size != r.action_size) {
    throw std::invalid_argument(
        "the reward is for " +
        task_with_sizes(r.task, r.observation_size, r.action_size) +
        "; the demonstrations are of " +
        task_with_sizes(demos.task, demos.observation_size, demos.action_size));
  }
  const int options = r.options();
  std::vector<EpisodeScore> scores;
  for (const DemoEpisode& e : demos.episodes) {
    const int64_t length = e.length();
    EpisodeScore score;
    score.source = e.source;
    score.length = e.length();
    if (e.rewards.size() == length) score.true_return = e.total_reward();
    // Raw float64 observations, as the run's demos were normalised.
    const EpisodeTensors t = episode_tensors(e);
    const torch::Tensor& raw = t.observations;
    const torch::Tensor executed = limits.clip(t.actions);
    const Segments& one = t.whole;
    torch::Tensor labels = torch::zeros({length}, torch::kLong);
    if (options > 0 && !e.options.empty()) {
      labels = torch::tensor(
          std::vector<int64_t>(e.options.begin(), e.options.end()));
      if (labels.min().item<int64_t>() < 0 ||
          labels.max().item<int64_t>() >= options) {
        throw std::invalid_argument("demonstration episode '" + e.source +
                                    "' has option labels outside 0.." +
                                    std::to_string(options - 1) +
                                    ", the options the reward is defined over");
      }
      score.options_from_labels = true;
    } else if (options > 0) {
      if (labeller == nullptr) {
        throw std::invalid_argument(
            "demonstration episode '" + e.source +
            "' has no option labels and no policy was given to decode them; "
            "the reward is defined over " +
            std::to_string(options) + " options");
      }
      labels =
          viterbi_options(*labeller, labeller->normalize(raw), executed, one);
    }
    const torch::Tensor prev = previous_options(labels, one, options);
    score.learned_return = reward.step_rewards(raw, prev, labels, executed)
                               .to(torch::kDouble)
                               .sum()
                               .item<double>();
    scores.push_back(score);
  }
  return scores;
}

double rank_correlation(const std::vector<double>& a,
                        const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument(
        "rank_correlation: " + std::to_string(a.size()) + " values against " +
        std::to_string(b.size()));
  }
  const size_t n = a.size();
  const auto is_nan = [](double v) { return std::isnan(v); };
  if (n < 2 || std::any_of(a.begin(), a.end(), is_nan) ||
      std::any_of(b.begin(), b.end(), is_nan)) {
    return NAN;
  }
  const auto ranks = [n](const std::vector<double>& v) {
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&v](size_t i, size_t j) { return v[i] < v[j]; });
    std::vector<double> rank(n);
    for (size_t i = 0; i < n;) {
      size_t j = i;
      while (j + 1 < n && v[order[j + 1]] == v[order[i]]) ++j;
      for (size_t k = i; k <= j; ++k) rank[order[k]] = (i + j) / 2.0;
      i = j + 1;
    }
    return rank;
  };
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double mean = (n - 1) / 2.0;
  double cov = 0, va = 0, vb = 0;
  for (size_t i = 0; i < n; ++i) {
    cov += (ra[i] - mean) * (rb[i] - mean);
    va += (ra[i] - mean) * (ra[i] - mean);
    vb += (rb[i] - mean) * (rb[i] - mean);
  }
  if (va == 0 || vb == 0) return NAN;
  return cov / std::sqrt(va * vb);
}

torch::Tensor reward_of_f(RewardForm form, const torch::Tensor& f) {
  switch (form) {
    case RewardForm::kSigmoid:
      return torch::sigmoid(f);
    case RewardForm::kSoftplus:
      return -log_one_minus_d(f);  // -log(1 - D), D = sigmoid(f)
    case RewardForm::kF:
      break;
  }
  return f;
}

torch::Tensor with_absorbing(const torch::Tensor& rewards,
                             const torch::Tensor& terminated, double gamma,
                             const torch::Tensor& absorbing) {
  return rewards +
         terminated.to(torch::kFloat) * (gamma / (1 - gamma)) * absorbing;
}

}  // namespace hairl
