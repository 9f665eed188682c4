#include "hairl/nn/option_policy.h"

#include <torch/torch.h>

namespace hairl {

OptionPolicyImpl::OptionPolicyImpl(int observation_size, int action_size,
                                   const PolicyConfig& config)
    : PolicyImpl(observation_size, action_size, config) {
  const int n = config_.options;
  const int e = config_.embedding;
  torch::Tensor context = torch::empty({n, e});
  torch::nn::init::orthogonal_(context);
  context_ = register_parameter("option_context", context);

  state_embedding_ = register_module("state_embedding",
                                     torch::nn::Linear(observation_size, e));
  state_norm_ = register_module(
      "state_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({e})));
  query_ = register_module("query", torch::nn::Linear(e, e));
  key_ = register_module("key", torch::nn::Linear(e, e));
  value_ = register_module("value", torch::nn::Linear(e, e));
  attention_out_ = register_module("attention_out", torch::nn::Linear(e, e));
  attention_dropout_ =
      register_module("attention_dropout", torch::nn::Dropout(config_.dropout));
  attention_norm_ = register_module(
      "attention_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({e})));
  feed_forward_in_ = register_module(
      "feed_forward_in", torch::nn::Linear(e, config_.feed_forward));
  feed_forward_out_ = register_module(
      "feed_forward_out", torch::nn::Linear(config_.feed_forward, e));
  feed_forward_dropout_ = register_module("feed_forward_dropout",
                                          torch::nn::Dropout(config_.dropout));
  feed_forward_norm_ =
      register_module("feed_forward_norm",
                      torch::nn::LayerNorm(torch::nn::LayerNormOptions({e})));
  logits_ = register_module("logits", torch::nn::Linear(2 * e, n));
  // Plain logits: the reference ends this MLP in a ReLU, so its initial
  // option logits could never be negative.
  initial_ = register_module(
      "initial",
      Mlp(observation_size, config_.actor_hidden, n, config_.activation));

  actor_ =
      register_module("actor", Mlp(observation_size + e, config_.actor_hidden,
                                   actor_outputs(), config_.activation));
  log_std_ = make_log_std(*actor_);
  critic_ = register_module(
      "critic",
      Mlp(observation_size, config_.critic_hidden, n, config_.activation));
}

torch::Tensor OptionPolicyImpl::option_logits(
    const torch::Tensor& normalized, const torch::Tensor& prev_option) {
  const int64_t batch = normalized.size(0);
  const int64_t n = config_.options;
  const int64_t e = config_.embedding;
  const int64_t heads = config_.heads;
  const int64_t width = e / heads;
  const torch::Tensor is_initial = prev_option.eq(n).unsqueeze(-1);
  // Rows at an episode's start take the initial-option MLP; a batch of only
  // such rows (or of none) computes one branch. One row (deployment) is
  // told apart without tensor reductions.
  const int64_t initial_rows = batch == 1
                                   ? int64_t{prev_option.item<int64_t>() == n}
                                   : is_initial.sum().item<int64_t>();
  if (initial_rows == batch) return initial_->forward(normalized);
  const bool any_initial = initial_rows > 0;

  const torch::Tensor state =
      state_norm_(torch::relu(state_embedding_(normalized)));
  const torch::Tensor prev_row =
      context_.detach().index_select(0, prev_option.clamp_max(n - 1));
  // Two query tokens per row, (B, 2, E), attend over all N option rows.
  const torch::Tensor tokens = torch::stack({state, prev_row}, 1);
  const torch::Tensor q =
      query_(tokens).view({batch, 2, heads, width}).transpose(1, 2);
  const torch::Tensor k =
      key_(context_).view({n, heads, width}).permute({1, 2, 0});
  const torch::Tensor v =
      value_(context_).view({n, heads, width}).transpose(0, 1);
  const torch::Tensor weights = attention_dropout_(
      torch::softmax(torch::matmul(q, k) / std::sqrt(double(width)), -1));
  const torch::Tensor attended = attention_out_(
      torch::matmul(weights, v).transpose(1, 2).reshape({batch, 2, e}));
  // Post-norm transformer block.
  torch::Tensor x = attention_norm_(tokens + attended);
  x = feed_forward_norm_(x + feed_forward_dropout_(feed_forward_out_(
                                 torch::relu(feed_forward_in_(x)))));
  const torch::Tensor logits = logits_(x.reshape({batch, 2 * e}));
  if (!any_initial) return logits;
  return torch::where(is_initial, initial_->forward(normalized), logits);
}

GaussianParams OptionPolicyImpl::action_distribution(
    const torch::Tensor& normalized, const torch::Tensor& option) {
  const torch::Tensor row = context_.detach().index_select(0, option);
  const torch::Tensor out = actor_->forward(torch::cat({normalized, row}, -1));
  return gaussian_head(out, log_std_);
}

torch::Tensor OptionPolicyImpl::option_values(const torch::Tensor& normalized) {
  return critic_->forward(normalized);
}

std::vector<torch::Tensor> OptionPolicyImpl::high_level_parameters() {
  std::vector<torch::Tensor> params = {context_};
  for (auto* module : std::vector<torch::nn::Module*>{
           state_embedding_.get(), state_norm_.get(), query_.get(), key_.get(),
           value_.get(), attention_out_.get(), attention_norm_.get(),
           feed_forward_in_.get(), feed_forward_out_.get(),
           feed_forward_norm_.get(), logits_.get(), initial_.get()}) {
    for (const auto& p : module->parameters()) params.push_back(p);
  }
  return params;
}

std::vector<torch::Tensor> OptionPolicyImpl::low_level_parameters() {
  std::vector<torch::Tensor> params = actor_->parameters();
  if (log_std_.defined()) params.push_back(log_std_);
  return params;
}

std::vector<torch::Tensor> OptionPolicyImpl::critic_parameters() {
  return critic_->parameters();
}

}  // namespace hairl
