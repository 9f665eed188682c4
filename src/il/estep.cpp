#include "hairl/il/estep.h"

#include <torch/torch.h>

#include <algorithm>

namespace hairl {

namespace {
// pi_phi(. | s, c) for every row and every option c, rows repeated N times
// (row r's option c is row r * N + c). Called without gradient, in eval mode.
GaussianParams every_option(PolicyImpl& policy,
                            const torch::Tensor& normalized) {
  const int n = policy.num_options();
  const torch::Tensor option =
      torch::arange(n, torch::kLong).repeat({normalized.size(0)});
  return policy.action_distribution(normalized.repeat_interleave(n, 0), option);
}
}  // namespace

OptionLikelihoods option_likelihoods(PolicyImpl& policy,
                                     const torch::Tensor& normalized,
                                     const torch::Tensor& actions) {
  torch::NoGradGuard no_grad;
  const EvalMode eval_mode(policy);
  const int64_t rows = normalized.size(0);
  const int n = policy.num_options();
  OptionLikelihoods out;
  // Every row with every previous option (0..N) and every option (0..N-1).
  const torch::Tensor prev = torch::arange(n + 1, torch::kLong).repeat({rows});
  out.log_high =
      torch::log_softmax(
          policy.option_logits(normalized.repeat_interleave(n + 1, 0), prev),
          -1)
          .view({rows, n + 1, n});
  out.log_low = gaussian_log_prob(every_option(policy, normalized),
                                  actions.repeat_interleave(n, 0))
                    .view({rows, n});
  return out;
}

std::vector<int64_t> viterbi_path(const torch::Tensor& log_high,
                                  const torch::Tensor& log_low) {
  const int64_t length = log_low.size(0), n = log_low.size(1);
  if (length == 0) return {};
  const torch::Tensor high_d = log_high.to(torch::kDouble).contiguous();
  const torch::Tensor low_d = log_low.to(torch::kDouble).contiguous();
  const auto high = high_d.accessor<double, 3>();
  const auto low = low_d.accessor<double, 2>();
  std::vector<double> delta(n), next(n);
  std::vector<int64_t> back(length * n, 0);
  for (int64_t c = 0; c < n; ++c) delta[c] = high[0][n][c] + low[0][c];
  for (int64_t t = 1; t < length; ++t) {
    for (int64_t c = 0; c < n; ++c) {
      int64_t best = 0;
      double best_value = delta[0] + high[t][0][c];
      for (int64_t p = 1; p < n; ++p) {
        const double value = delta[p] + high[t][p][c];
        if (value > best_value) best_value = value, best = p;
      }
      next[c] = best_value + low[t][c];
      back[t * n + c] = best;
    }
    delta.swap(next);
  }
  std::vector<int64_t> path(length);
  path[length - 1] =
      std::max_element(delta.begin(), delta.end()) - delta.begin();
  for (int64_t t = length - 1; t > 0; --t) {
    path[t - 1] = back[t * n + path[t]];
  }
  return path;
}

torch::Tensor viterbi_options(PolicyImpl& policy,
                              const torch::Tensor& normalized,
                              const torch::Tensor& actions,
                              const Segments& segments) {
  const OptionLikelihoods likelihoods =
      option_likelihoods(policy, normalized, actions);
  torch::Tensor options = torch::zeros({normalized.size(0)}, torch::kLong);
  int64_t* out = options.data_ptr<int64_t>();
  for (int64_t s = 0; s < segments.count(); ++s) {
    std::vector<int64_t> rows(segments.lengths[s]);
    for (int64_t t = 0; t < segments.lengths[s]; ++t) {
      rows[t] = segments.row(s, t);
    }
    const torch::Tensor index = torch::tensor(rows, torch::kLong);
    const std::vector<int64_t> path =
        viterbi_path(likelihoods.log_high.index_select(0, index),
                     likelihoods.log_low.index_select(0, index));
    for (size_t t = 0; t < rows.size(); ++t) out[rows[t]] = path[t];
  }
  return options;
}

torch::Tensor nearest_mean_options(PolicyImpl& policy,
                                   const torch::Tensor& normalized,
                                   const torch::Tensor& actions) {
  torch::NoGradGuard no_grad;
  const EvalMode eval_mode(policy);
  const int64_t rows = normalized.size(0);
  const int n = policy.num_options();
  const torch::Tensor distance =
      (actions.repeat_interleave(n, 0) - every_option(policy, normalized).mean)
          .pow(2)
          .sum(-1);
  return distance.view({rows, n}).argmin(-1);
}

}  // namespace hairl
