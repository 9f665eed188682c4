// A flat MLP Gaussian policy with a state-value critic: the one-option case
// of the policy interface (experts, GAIL/AIRL baselines, flat BC).
#pragma once

#include <torch/nn/modules/linear.h>

#include "hairl/nn/mlp.h"
#include "hairl/nn/policy.h"

namespace hairl {

class FlatPolicyImpl : public PolicyImpl {
 public:
  FlatPolicyImpl(int observation_size, int action_size,
                 const PolicyConfig& config);

  torch::Tensor option_logits(const torch::Tensor& normalized,
                              const torch::Tensor& prev_option) override;
  GaussianParams action_distribution(const torch::Tensor& normalized,
                                     const torch::Tensor& option) override;
  torch::Tensor option_values(const torch::Tensor& normalized) override;

  std::vector<torch::Tensor> high_level_parameters() override { return {}; }
  std::vector<torch::Tensor> low_level_parameters() override;
  std::vector<torch::Tensor> critic_parameters() override;

 private:
  Mlp actor_{nullptr};     // hidden layers, then mean (and log-std) outputs
  torch::Tensor log_std_;  // "parameter" mode only
  Mlp critic_{nullptr};
};

}  // namespace hairl
