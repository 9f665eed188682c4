// A multilayer perceptron: Linear layers with an activation between them.
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/modules/linear.h>

#include <vector>

#include "hairl/core/config.h"

namespace hairl {

enum class Activation { kRelu, kTanh };
const EnumNames<Activation>& enum_names(Activation);

class MlpImpl : public torch::nn::Module {
 public:
  // `activation` between the layers, none after the last one.
  MlpImpl(int inputs, const std::vector<int>& hidden, int outputs,
          Activation activation);
  torch::Tensor forward(const torch::Tensor& x);
  // The last Linear layer, for output-specific initialisation.
  torch::nn::Linear& output_layer() { return output_; }

 private:
  torch::nn::Sequential layers_;
  torch::nn::Linear output_{nullptr};
};
TORCH_MODULE(Mlp);

}  // namespace hairl
