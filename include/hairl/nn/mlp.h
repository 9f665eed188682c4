// A multilayer perceptron: Linear layers with an activation between them.
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/modules/linear.h>

#include <string>
#include <vector>

namespace hairl {

class MlpImpl : public torch::nn::Module {
 public:
  // `activation`: "relu" or "tanh"; none after the last layer.
  MlpImpl(int inputs, const std::vector<int>& hidden, int outputs,
          const std::string& activation);
  torch::Tensor forward(const torch::Tensor& x);
  // The last Linear layer, for output-specific initialisation.
  torch::nn::Linear& output_layer() { return output_; }

 private:
  torch::nn::Sequential layers_;
  torch::nn::Linear output_{nullptr};
};
TORCH_MODULE(Mlp);

}  // namespace hairl
