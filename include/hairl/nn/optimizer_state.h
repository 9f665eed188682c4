// An optimizer's state in a run's state.pt.
#pragma once

#include <torch/optim/optimizer.h>
#include <torch/serialize/archive.h>

#include <string>

namespace hairl {

void save_optimizer(torch::serialize::OutputArchive& archive,
                    const std::string& key,
                    const torch::optim::Optimizer& optimizer);

// Loads the state and gives each parameter the optimizer has stepped a zero
// gradient. In the saving process such a parameter held a gradient (zero_grad
// zeroes it but keeps it), and Adam skips a parameter without one, so without
// it a resumed run would skip the steps of a parameter that a minibatch does
// not reach (the initial option's logits) where the uninterrupted run takes
// them with a zero gradient.
void load_optimizer(torch::serialize::InputArchive& archive,
                    const std::string& key, torch::optim::Optimizer& optimizer);

}  // namespace hairl
