#include "hairl/nn/discriminator.h"

#include <torch/torch.h>

#include <algorithm>
#include <stdexcept>

namespace hairl {

void DiscriminatorConfig::validate() const {
  if (hidden.empty()) {
    throw std::invalid_argument(
        "discriminator config: hidden needs at least one layer");
  }
  for (int h : hidden) {
    if (h < 1) {
      throw std::invalid_argument(
          "discriminator config: hidden widths must be positive");
    }
  }
}

DiscriminatorImpl::DiscriminatorImpl(int observation_size, int action_size,
                                     int options,
                                     const DiscriminatorConfig& config)
    : config_(config), options_(options) {
  config.validate();
  const int outputs = options > 0 ? (options + 1) * options : 1;
  network_ = register_module(
      "network", Mlp(observation_size + (config.state_only ? 0 : action_size),
                     config.hidden, outputs, config.activation));
  absorbing_ = register_parameter("absorbing", torch::zeros({}));
  if (config.shaped) {
    potential_ = register_module(
        "potential",
        Mlp(observation_size, config.hidden, 1, config.activation));
  }
}

torch::Tensor DiscriminatorImpl::forward(const torch::Tensor& normalized,
                                         const torch::Tensor& prev_option,
                                         const torch::Tensor& option,
                                         const torch::Tensor& action) {
  const torch::Tensor all = network_->forward(
      config_.state_only ? normalized : torch::cat({normalized, action}, -1));
  if (options_ == 0) return all.squeeze(-1);
  const torch::Tensor pair = prev_option * options_ + option;
  return all.gather(-1, pair.unsqueeze(-1)).squeeze(-1);
}

torch::Tensor DiscriminatorImpl::shaping(const torch::Tensor& normalized,
                                         const torch::Tensor& next_normalized,
                                         const torch::Tensor& ended,
                                         double gamma) {
  if (!config_.shaped) {
    throw std::logic_error("shaping: the discriminator has no potential");
  }
  const torch::Tensor h = potential_->forward(normalized).squeeze(-1);
  const torch::Tensor next_h =
      potential_->forward(next_normalized).squeeze(-1).masked_fill(ended, 0);
  return gamma * next_h - h;
}

torch::Tensor log_d(const torch::Tensor& logit) {
  return torch::log_sigmoid(logit);
}

torch::Tensor log_one_minus_d(const torch::Tensor& logit) {
  return torch::log_sigmoid(-logit);
}

double best_threshold_accuracy(const torch::Tensor& expert_scores,
                               const torch::Tensor& policy_scores) {
  const int64_t experts = expert_scores.numel();
  const int64_t policies = policy_scores.numel();
  if (experts == 0 || policies == 0) return 0.5;
  // Descending by score: the first k rows are called expert.
  const torch::Tensor scores =
      torch::cat({expert_scores.flatten(), policy_scores.flatten()})
          .to(torch::kDouble);
  const torch::Tensor is_expert =
      torch::cat({torch::ones({experts}, torch::kDouble),
                  torch::zeros({policies}, torch::kDouble)});
  const torch::Tensor order = std::get<1>(scores.sort(0, /*descending=*/true));
  const torch::Tensor sorted = scores.index_select(0, order);
  const torch::Tensor expert_hits = is_expert.index_select(0, order).cumsum(0);
  const torch::Tensor policy_misses =
      torch::arange(1, experts + policies + 1, torch::kDouble) - expert_hits;
  torch::Tensor balanced =
      (expert_hits / experts + 1 - policy_misses / policies) / 2;
  // A threshold falls only between distinct scores.
  const torch::Tensor cut =
      torch::cat({sorted.slice(0, 0, -1) > sorted.slice(0, 1),
                  torch::ones({1}, torch::kBool)});
  balanced = balanced.masked_fill(cut.logical_not(), 0.5);
  return std::max(0.5, balanced.max().item<double>());
}

}  // namespace hairl
