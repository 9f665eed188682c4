#include "hairl/nn/optimizer_state.h"

#include <torch/torch.h>

namespace hairl {

void save_optimizer(torch::serialize::OutputArchive& archive,
                    const std::string& key,
                    const torch::optim::Optimizer& optimizer) {
  torch::serialize::OutputArchive state;
  optimizer.save(state);
  archive.write(key, state);
}

void load_optimizer(torch::serialize::InputArchive& archive,
                    const std::string& key,
                    torch::optim::Optimizer& optimizer) {
  torch::serialize::InputArchive state;
  archive.read(key, state);
  optimizer.load(state);
  // Optimizer::state() is keyed by the parameter's TensorImpl address.
  for (auto& group : optimizer.param_groups()) {
    for (auto& param : group.params()) {
      const auto stepped = optimizer.state().find(
          c10::guts::to_string(param.unsafeGetTensorImpl()));
      if (stepped != optimizer.state().end() && !param.grad().defined()) {
        param.mutable_grad() = torch::zeros_like(param);
      }
    }
  }
}

}  // namespace hairl
