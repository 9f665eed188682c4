#include "hairl/il/behaviour_cloning.h"

#include <torch/torch.h>

#include <algorithm>

namespace hairl {

BehaviourCloning::BehaviourCloning(Policy policy, double lr, int minibatch)
    : policy_(std::move(policy)), minibatch_(minibatch) {
  std::vector<torch::Tensor> params = policy_->high_level_parameters();
  for (const auto& t : policy_->low_level_parameters()) params.push_back(t);
  optimizer_ = std::make_unique<torch::optim::Adam>(
      params, torch::optim::AdamOptions(lr));
}

BehaviourCloning::~BehaviourCloning() = default;

double BehaviourCloning::fit(const torch::Tensor& normalized,
                             const torch::Tensor& labels,
                             const torch::Tensor& prev,
                             const torch::Tensor& actions, int epochs,
                             bool fit_std, at::Generator& generator) {
  const int64_t rows = normalized.size(0);
  policy_->train();
  double loss_sum = 0;
  int batches = 0;
  for (int epoch = 0; epoch < epochs; ++epoch) {
    const torch::Tensor order = torch::randperm(rows, generator, torch::kLong);
    for (int64_t first = 0; first < rows; first += minibatch_) {
      const torch::Tensor idx =
          order.narrow(0, first, std::min<int64_t>(minibatch_, rows - first));
      const torch::Tensor obs = normalized.index_select(0, idx);
      const torch::Tensor option = labels.index_select(0, idx);
      const torch::Tensor action = actions.index_select(0, idx);
      const PolicyEvaluation ev = hairl::evaluate(
          *policy_, obs, prev.index_select(0, idx), option, action);
      torch::Tensor log_prob_low = ev.log_prob_low;
      if (!fit_std) {
        GaussianParams gaussian = policy_->action_distribution(obs, option);
        gaussian.log_std = gaussian.log_std.detach();
        log_prob_low = gaussian_log_prob(gaussian, action);
      }
      const torch::Tensor loss = -(ev.log_prob_high + log_prob_low).mean();
      optimizer_->zero_grad();
      loss.backward();
      optimizer_->step();
      if (epoch + 1 == epochs) {
        loss_sum += loss.item<double>();
        ++batches;
      }
    }
  }
  policy_->eval();
  return loss_sum / std::max(1, batches);
}

}  // namespace hairl
