// A multilayer perceptron: Linear layers with an activation between them.
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>

#include <string>
#include <vector>

namespace hairl {

class MlpImpl : public torch::nn::Module {
 public:
  // `activation`: "relu" or "tanh"; none after the last layer.
  MlpImpl(int inputs, const std::vector<int>& hidden, int outputs,
          const std::string& activation);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Sequential layers_;
};
TORCH_MODULE(Mlp);

}  // namespace hairl
