#include "hairl/rl/control_limits.h"

#include <torch/torch.h>

namespace hairl {

ControlLimits::ControlLimits(const mjModel& model) {
  const ControlRange range = control_range(model);
  low_ = torch::from_blob(const_cast<double*>(range.low.data()),
                          {range.low.size()}, torch::kDouble)
             .to(torch::kFloat);
  high_ = torch::from_blob(const_cast<double*>(range.high.data()),
                           {range.high.size()}, torch::kDouble)
              .to(torch::kFloat);
}

torch::Tensor ControlLimits::clip(const torch::Tensor& actions) const {
  return torch::max(torch::min(actions, high_), low_);
}

}  // namespace hairl
