// The E-step: option labels for unannotated demonstrations.
//
// Two ways, both offered: the MAP option path under the current
// hierarchical policy (Viterbi, as the reference and Option-GAIL do), and
// samples from the variational posterior (the paper's Algorithm 1; see
// PosteriorImpl::sample).
#pragma once

#include <torch/types.h>

#include <vector>

#include "hairl/nn/policy.h"
#include "hairl/rl/segments.h"

namespace hairl {

// What the policy thinks of every option at every row, without gradient:
// log_high (T, N+1, N) is log pi_theta(c | s_t, c') for every previous
// option c' (row N: the dummy first-step option), log_low (T, N) is
// log pi_phi(a_t | s_t, c).
struct OptionLikelihoods {
  torch::Tensor log_high;
  torch::Tensor log_low;
};
OptionLikelihoods option_likelihoods(PolicyImpl& policy,
                                     const torch::Tensor& normalized,
                                     const torch::Tensor& actions);

// The most likely option path of one sequence of L steps:
//   delta_0[c] = log_high[0][N][c] + log_low[0][c],
//   delta_t[c] = max_c' (delta_{t-1}[c'] + log_high[t][c'][c]) + log_low[t][c].
std::vector<int64_t> viterbi_path(const torch::Tensor& log_high,
                                  const torch::Tensor& log_low);

// viterbi_path of every sequence, as (T) long in row order.
torch::Tensor viterbi_options(PolicyImpl& policy,
                              const torch::Tensor& normalized,
                              const torch::Tensor& actions,
                              const Segments& segments);

// Each step's option whose low-level mean is nearest its action, as k-means
// assigns points: the first E-steps of hard EM from an untrained policy,
// where the learned variances would let one option take all the data.
torch::Tensor nearest_mean_options(PolicyImpl& policy,
                                   const torch::Tensor& normalized,
                                   const torch::Tensor& actions);

}  // namespace hairl
