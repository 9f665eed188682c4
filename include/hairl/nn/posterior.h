// The variational posterior of the directed-information term:
// P_omega(Z_t | S_0..t, Z_0..t-1), a GRU over (S_t, one-hot Z_{t-1}) (the
// dummy option N at t = 0, so N + 1 one-hot entries) and a linear map to N
// logits. Sequences are episodes: a segment's hidden state starts at zero.
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/rnn.h>

#include "hairl/rl/segments.h"

namespace hairl {

struct PosteriorConfig {
  int hidden = 64;
  int layers = 2;

  template <class V>
  void visit(V& v) {
    v("hidden", hidden);
    v("layers", layers);
  }
  void validate() const;
};

class PosteriorImpl : public torch::nn::Module {
 public:
  PosteriorImpl(int observation_size, int options,
                const PosteriorConfig& config);

  // log P_omega(. | ...) for every row, (T, N): `normalized` (T, D) and
  // prev_option (T, long, N at a sequence's first step) grouped by
  // `segments`, with teacher forcing (the given previous options).
  torch::Tensor log_probs(const torch::Tensor& normalized,
                          const torch::Tensor& prev_option,
                          const Segments& segments);

  // Samples each sequence's options from the posterior, one step at a
  // time, feeding back the sampled option (the paper's E-step). Returns
  // (T) long. Draws from `generator`, or from LibTorch's default one when
  // none is given.
  torch::Tensor sample(const torch::Tensor& normalized,
                       const Segments& segments,
                       c10::optional<at::Generator> generator = c10::nullopt);

  int options() const { return options_; }

 private:
  torch::Tensor inputs(const torch::Tensor& normalized,
                       const torch::Tensor& prev_option) const;
  int options_;
  torch::nn::GRU gru_{nullptr};
  torch::nn::Linear head_{nullptr};
};
TORCH_MODULE(Posterior);

}  // namespace hairl
