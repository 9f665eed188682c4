#include "hairl/nn/mlp.h"

#include <torch/nn/modules/activation.h>
#include <torch/nn/modules/linear.h>

namespace hairl {

const EnumNames<Activation>& enum_names(Activation) {
  static const EnumNames<Activation> names = {{Activation::kRelu, "relu"},
                                              {Activation::kTanh, "tanh"}};
  return names;
}

MlpImpl::MlpImpl(int inputs, const std::vector<int>& hidden, int outputs,
                 Activation activation) {
  int width = inputs;
  for (int h : hidden) {
    layers_->push_back(torch::nn::Linear(width, h));
    if (activation == Activation::kRelu) {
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
