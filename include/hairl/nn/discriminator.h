// The adversarial discriminator of AIRL and GAIL, on the extended space.
//
// f(S, Z, Z', A) is one MLP trunk on (S, A) with an output per (Z_prev, Z)
// pair, (N+1) * N outputs (the reference has a whole MLP per pair: the
// shared trunk costs one pass instead of (N+1) * N). A flat discriminator
// f(S, A) has one output. What D is made of differs by kind, so it is given
// as a logit:
//   AIRL: D = exp f / (exp f + pi(Z', A | S, Z)), logit(D) = f - log pi;
//   GAIL: D = sigmoid(f), logit(D) = f.
// Everything downstream (loss, rewards) works on logit(D), in log space, so
// that a policy density of e^40 or e^-40 stays finite.
#pragma once

#include <torch/nn/module.h>

#include <string>
#include <vector>

#include "hairl/nn/mlp.h"

namespace hairl {

struct DiscriminatorConfig {
  std::vector<int> hidden = {256, 256};
  Activation activation = Activation::kRelu;
  // f(S, Z, Z') without the action: a reward of states and option choices
  // only, like AIRL's state-only reward (what transfers to new dynamics).
  bool state_only = false;
  // AIRL's shaped form (Fu et al. 2018): f = g + gamma h(S') - h(S), with g
  // the network above and h a potential of the state. At the optimum h
  // takes up the expert's value and g the reward, where an unshaped f is
  // the expert's advantage; g alone is the exported reward.
  bool shaped = false;

  template <class V>
  void visit(V& v) {
    v("hidden", hidden);
    v("activation", activation);
    v("state_only", state_only);
    v("shaped", shaped);
  }
  void validate() const;
};

class DiscriminatorImpl : public torch::nn::Module {
 public:
  // `options` = N; 0 makes the flat f(S, A).
  DiscriminatorImpl(int observation_size, int action_size, int options,
                    const DiscriminatorConfig& config);

  // g for each row (f itself unless shaped); prev_option in 0..N (N: the
  // episode's first step), option in 0..N-1; both ignored by a flat
  // discriminator.
  torch::Tensor forward(const torch::Tensor& normalized,
                        const torch::Tensor& prev_option,
                        const torch::Tensor& option,
                        const torch::Tensor& action);

  // f of the absorbing state that follows a termination (Kostrikov et al.,
  // "Discriminator-Actor-Critic", 2019): one learned value, a 0-d tensor.
  // The reward of ending an episode is learned with it, not fixed by the
  // sign of the reward (a positive reward keeps a policy alive at any cost,
  // a negative one teaches it to fall).
  torch::Tensor absorbing() const { return absorbing_; }

  // What the shaped f adds to g: gamma h(S') - h(S), with h(S') taken as 0
  // where the episode `ended` (terminated) at the step. Only a shaped
  // discriminator has h (std::logic_error otherwise).
  torch::Tensor shaping(const torch::Tensor& normalized,
                        const torch::Tensor& next_normalized,
                        const torch::Tensor& ended, double gamma);

  int options() const { return options_; }
  const DiscriminatorConfig& config() const { return config_; }

 private:
  DiscriminatorConfig config_;
  int options_;
  Mlp network_{nullptr};
  Mlp potential_{nullptr};  // h, when shaped
  torch::Tensor absorbing_;
};
TORCH_MODULE(Discriminator);

// log D and log(1 - D) from logit(D), finite for every finite logit.
torch::Tensor log_d(const torch::Tensor& logit);
torch::Tensor log_one_minus_d(const torch::Tensor& logit);

// The best balanced accuracy (mean of the expert and policy shares) of
// "expert if score > t" over every threshold t: how well a score alone tells
// the samples apart, whatever its offset. 0.5 at worst (t beyond every score).
double best_threshold_accuracy(const torch::Tensor& expert_scores,
                               const torch::Tensor& policy_scores);

}  // namespace hairl
