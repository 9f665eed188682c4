#include "hairl/nn/flat_policy.h"

#include <torch/torch.h>

namespace hairl {

FlatPolicyImpl::FlatPolicyImpl(int observation_size, int action_size,
                               const PolicyConfig& config)
    : PolicyImpl(observation_size, action_size, config) {
  actor_ = register_module("actor", Mlp(observation_size, config_.actor_hidden,
                                        actor_outputs(), config_.activation));
  log_std_ = make_log_std(*actor_);
  critic_ = register_module(
      "critic",
      Mlp(observation_size, config_.critic_hidden, 1, config_.activation));
}

torch::Tensor FlatPolicyImpl::option_logits(const torch::Tensor& normalized,
                                            const torch::Tensor&) {
  return torch::zeros({normalized.size(0), 1}, normalized.options());
}

GaussianParams FlatPolicyImpl::action_distribution(
    const torch::Tensor& normalized, const torch::Tensor&) {
  const torch::Tensor out = actor_->forward(normalized);
  return gaussian_head(out, log_std_);
}

torch::Tensor FlatPolicyImpl::option_values(const torch::Tensor& normalized) {
  return critic_->forward(normalized);
}

std::vector<torch::Tensor> FlatPolicyImpl::low_level_parameters() {
  std::vector<torch::Tensor> params = actor_->parameters();
  if (log_std_.defined()) params.push_back(log_std_);
  return params;
}

std::vector<torch::Tensor> FlatPolicyImpl::critic_parameters() {
  return critic_->parameters();
}

}  // namespace hairl
