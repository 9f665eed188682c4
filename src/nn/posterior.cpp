#include "hairl/nn/posterior.h"

#include <torch/torch.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace hairl {

void PosteriorConfig::validate() const {
  if (hidden < 1 || layers < 1) {
    throw std::invalid_argument(
        "posterior config: hidden and layers must be positive");
  }
}

PosteriorImpl::PosteriorImpl(int observation_size, int options,
                             const PosteriorConfig& config)
    : options_(options) {
  config.validate();
  gru_ = register_module(
      "gru", torch::nn::GRU(torch::nn::GRUOptions(
                                observation_size + options + 1, config.hidden)
                                .num_layers(config.layers)));
  head_ = register_module("head", torch::nn::Linear(config.hidden, options));
}

torch::Tensor PosteriorImpl::inputs(const torch::Tensor& normalized,
                                    const torch::Tensor& prev_option) const {
  return torch::cat(
      {normalized,
       torch::one_hot(prev_option, options_ + 1).to(normalized.dtype())},
      -1);
}

torch::Tensor PosteriorImpl::log_probs(const torch::Tensor& normalized,
                                       const torch::Tensor& prev_option,
                                       const Segments& segments) {
  const torch::Tensor x = inputs(normalized, prev_option);
  // Sequences are padded at their ends (the GRU is causal, so padding never
  // reaches a valid step) in groups of similar length, at most twice the
  // cells they need. (LibTorch's packed sequences are 10x slower on CPU.)
  std::vector<int64_t> order(segments.count());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int64_t a, int64_t b) {
    return segments.lengths[a] > segments.lengths[b];
  });
  std::vector<torch::Tensor> outputs, row_indices;
  for (size_t first = 0; first < order.size();) {
    const int64_t longest = segments.lengths[order[first]];
    size_t last = first;
    while (last < order.size() && 2 * segments.lengths[order[last]] > longest) {
      ++last;
    }
    const int64_t count = static_cast<int64_t>(last - first);
    std::vector<int64_t> rows, cells;
    for (int64_t j = 0; j < count; ++j) {
      const int64_t s = order[first + j];
      for (int64_t t = 0; t < segments.lengths[s]; ++t) {
        rows.push_back(segments.row(s, t));
        cells.push_back(t * count + j);
      }
    }
    const torch::Tensor row_index = torch::tensor(rows, torch::kLong);
    const torch::Tensor cell_index = torch::tensor(cells, torch::kLong);
    const torch::Tensor padded =
        torch::zeros({longest * count, x.size(-1)})
            .index_copy(0, cell_index, x.index_select(0, row_index))
            .view({longest, count, x.size(-1)});
    const torch::Tensor hidden =
        std::get<0>(gru_->forward(padded)).reshape({longest * count, -1});
    outputs.push_back(hidden.index_select(0, cell_index));
    row_indices.push_back(row_index);
    first = last;
  }
  const torch::Tensor log_p =
      torch::log_softmax(head_->forward(torch::cat(outputs)), -1);
  return torch::zeros({x.size(0), options_})
      .index_copy(0, torch::cat(row_indices), log_p);
}

torch::Tensor PosteriorImpl::sample(const torch::Tensor& normalized,
                                    const Segments& segments,
                                    c10::optional<at::Generator> generator) {
  torch::NoGradGuard no_grad;
  const int64_t count = segments.count();
  torch::Tensor options = torch::zeros({normalized.size(0)}, torch::kLong);
  torch::Tensor prev = torch::full({count}, options_, torch::kLong);
  torch::Tensor hidden = torch::zeros(
      {gru_->options.num_layers(), count, gru_->options.hidden_size()});
  std::vector<int64_t> rows(count);
  for (int64_t t = 0; t < segments.longest(); ++t) {
    // Finished sequences keep stepping on their last row; those samples
    // are not stored.
    for (int64_t s = 0; s < count; ++s) {
      rows[s] = segments.row(s, std::min(t, segments.lengths[s] - 1));
    }
    const torch::Tensor obs =
        normalized.index_select(0, torch::tensor(rows, torch::kLong));
    auto [out, next] = gru_->forward(inputs(obs, prev).unsqueeze(0), hidden);
    hidden = next;
    const torch::Tensor probs = torch::softmax(head_->forward(out[0]), -1);
    const torch::Tensor drawn =
        torch::multinomial(probs, 1, false, generator).squeeze(-1);
    const int64_t* d = drawn.data_ptr<int64_t>();
    int64_t* o = options.data_ptr<int64_t>();
    for (int64_t s = 0; s < count; ++s) {
      if (t < segments.lengths[s]) o[rows[s]] = d[s];
    }
    prev = drawn;
  }
  return options;
}

}  // namespace hairl
