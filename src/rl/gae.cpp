#include "hairl/rl/gae.h"

#include <torch/torch.h>

namespace hairl {

Advantages compute_gae(const torch::Tensor& rewards,
                       const torch::Tensor& values,
                       const torch::Tensor& episode_end,
                       const torch::Tensor& last_value, int steps, int envs,
                       double gamma, double lambda) {
  const torch::Tensor r = rewards.to(torch::kDouble).contiguous();
  const torch::Tensor v = values.to(torch::kDouble).contiguous();
  const torch::Tensor end = episode_end.to(torch::kBool).contiguous();
  const torch::Tensor last = last_value.to(torch::kDouble).contiguous();
  torch::Tensor advantages = torch::zeros({steps * envs}, torch::kDouble);
  const double* pr = r.data_ptr<double>();
  const double* pv = v.data_ptr<double>();
  const bool* pend = end.data_ptr<bool>();
  const double* plast = last.data_ptr<double>();
  double* pa = advantages.data_ptr<double>();
  for (int b = 0; b < envs; ++b) {
    double running = 0.0;
    for (int t = steps - 1; t >= 0; --t) {
      const int i = t * envs + b;
      const double next_value = t == steps - 1 ? plast[b] : pv[i + envs];
      const double continues = pend[i] ? 0.0 : 1.0;
      const double delta = pr[i] + gamma * next_value * continues - pv[i];
      running = delta + gamma * lambda * continues * running;
      pa[i] = running;
    }
  }
  Advantages out;
  out.advantages = advantages.to(torch::kFloat);
  out.returns = (advantages + v).to(torch::kFloat);
  return out;
}

}  // namespace hairl
