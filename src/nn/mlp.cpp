#include "hairl/nn/mlp.h"

#include <torch/nn/modules/activation.h>
#include <torch/nn/modules/linear.h>

#include <stdexcept>

namespace hairl {

MlpImpl::MlpImpl(int inputs, const std::vector<int>& hidden, int outputs,
                 const std::string& activation) {
  if (activation != "relu" && activation != "tanh") {
    throw std::invalid_argument("activation is '" + activation +
                                "'; expected 'relu' or 'tanh'");
  }
  int width = inputs;
  for (int h : hidden) {
    layers_->push_back(torch::nn::Linear(width, h));
    if (activation == "relu") {
      layers_->push_back(torch::nn::ReLU());
    } else {
      layers_->push_back(torch::nn::Tanh());
    }
    width = h;
  }
  output_ = torch::nn::Linear(width, outputs);
  layers_->push_back(output_);
  register_module("layers", layers_);
}

torch::Tensor MlpImpl::forward(const torch::Tensor& x) {
  return layers_->forward(x);
}

}  // namespace hairl
