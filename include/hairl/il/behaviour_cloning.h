// Behaviour cloning: maximum likelihood of the demos' options and actions
// under the policy. The algos bc and hbc are this alone; the adversarial
// algos use it as their warm start and, optionally, between PPO updates.
#pragma once

#include <torch/types.h>

#include <memory>

#include "hairl/nn/policy.h"

namespace torch::optim {
class Adam;
}  // namespace torch::optim

namespace hairl {

class BehaviourCloning {
 public:
  // Fits both levels of `policy` with Adam at `lr`, `minibatch` rows a step.
  BehaviourCloning(Policy policy, double lr, int minibatch);
  ~BehaviourCloning();

  // `epochs` passes over the demos in shuffled minibatches: `normalized`
  // observations (N, D), their options `labels` and previous options
  // `prev` (N, long), `actions` (N, A). With `fit_std` false the low
  // level's log-std gets no gradient (only the means are fitted). Draws
  // from `generator`. Returns the last epoch's mean loss.
  double fit(const torch::Tensor& normalized, const torch::Tensor& labels,
             const torch::Tensor& prev, const torch::Tensor& actions,
             int epochs, bool fit_std, at::Generator& generator);

  // The optimiser, for a run's state.
  torch::optim::Adam& optimizer() { return *optimizer_; }

 private:
  Policy policy_;
  int minibatch_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
};

}  // namespace hairl
