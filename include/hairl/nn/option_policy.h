// The SA (skill-action) hierarchical policy of H-AIRL.
//
// High level pi_theta(Z' | S, Z): two query tokens, the state embedding and
// the previous option's row of the option context matrix W_C, attend over all
// N rows of W_C in one post-norm transformer block; the two output tokens are
// concatenated and mapped to N logits. The dummy previous option N (t = 0)
// has its logits from a separate MLP on S. W_C learns only through the
// attention's keys and values: the query row and the low level's input are
// detached from it.
// Low level pi_phi(A | S, Z): an MLP Gaussian on concat(S, W_C[Z]).
// Critic Q(S, Z): an MLP with one output per option.
#pragma once

#include <torch/nn/modules/dropout.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/normalization.h>

#include "hairl/nn/mlp.h"
#include "hairl/nn/policy.h"

namespace hairl {

class OptionPolicyImpl : public PolicyImpl {
 public:
  OptionPolicyImpl(int observation_size, int action_size,
                   const PolicyConfig& config);

  torch::Tensor option_logits(const torch::Tensor& normalized,
                              const torch::Tensor& prev_option) override;
  GaussianParams action_distribution(const torch::Tensor& normalized,
                                     const torch::Tensor& option) override;
  torch::Tensor option_values(const torch::Tensor& normalized) override;

  std::vector<torch::Tensor> high_level_parameters() override;
  std::vector<torch::Tensor> low_level_parameters() override;
  std::vector<torch::Tensor> critic_parameters() override;

  // W_C, (N, E).
  const torch::Tensor& option_context() const { return context_; }

 private:
  torch::Tensor context_;
  // High level.
  torch::nn::Linear state_embedding_{nullptr};
  torch::nn::LayerNorm state_norm_{nullptr};
  // Multi-head attention, written out: the keys and values are the same N
  // rows for every batch element, so they are projected once per call.
  torch::nn::Linear query_{nullptr}, key_{nullptr}, value_{nullptr},
      attention_out_{nullptr};
  torch::nn::Dropout attention_dropout_{nullptr};
  torch::nn::LayerNorm attention_norm_{nullptr};
  torch::nn::Linear feed_forward_in_{nullptr}, feed_forward_out_{nullptr};
  torch::nn::Dropout feed_forward_dropout_{nullptr};
  torch::nn::LayerNorm feed_forward_norm_{nullptr};
  torch::nn::Linear logits_{nullptr};
  Mlp initial_{nullptr};
  // Low level and critic.
  Mlp actor_{nullptr};
  torch::Tensor log_std_;  // "parameter" mode only
  Mlp critic_{nullptr};
};

}  // namespace hairl
