#include "hairl/nn/discriminator.h"

#include <torch/torch.h>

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
  if (activation != "relu" && activation != "tanh") {
    throw std::invalid_argument("discriminator config: activation is '" +
                                activation + "'; expected 'relu' or 'tanh'");
  }
}

DiscriminatorImpl::DiscriminatorImpl(int observation_size, int action_size,
                                     int options,
                                     const DiscriminatorConfig& config)
    : options_(options) {
  config.validate();
  const int outputs = options > 0 ? (options + 1) * options : 1;
  network_ = register_module(
      "network", Mlp(observation_size + action_size, config.hidden, outputs,
                     config.activation));
  absorbing_ = register_parameter("absorbing", torch::zeros({}));
}

torch::Tensor DiscriminatorImpl::forward(const torch::Tensor& normalized,
                                         const torch::Tensor& prev_option,
                                         const torch::Tensor& option,
                                         const torch::Tensor& action) {
  const torch::Tensor all =
      network_->forward(torch::cat({normalized, action}, -1));
  if (options_ == 0) return all.squeeze(-1);
  const torch::Tensor pair = prev_option * options_ + option;
  return all.gather(-1, pair.unsqueeze(-1)).squeeze(-1);
}

torch::Tensor log_d(const torch::Tensor& logit) {
  return torch::log_sigmoid(logit);
}

torch::Tensor log_one_minus_d(const torch::Tensor& logit) {
  return torch::log_sigmoid(-logit);
}

}  // namespace hairl
