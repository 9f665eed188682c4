// The GRU variational posterior of the directed-information term.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "hairl/nn/posterior.h"
#include "hairl/rl/segments.h"

namespace hairl {
namespace {

struct Synthetic {
  torch::Tensor observations, options;
  Segments segments;
};
Synthetic synthetic_sequences(int count, int length,
                              const torch::Tensor& means) {
  const int64_t options = means.size(0);
  Synthetic s;
  s.observations = torch::empty({count * length, 3});
  s.options = torch::empty({count * length}, torch::kLong);
  for (int i = 0; i < count; ++i) {
    s.segments.starts.push_back(i * length);
    s.segments.lengths.push_back(length);
    int64_t z = torch::randint(options, {1}).item<int64_t>();
    for (int t = 0; t < length; ++t) {
      if (torch::rand({1}).item<double>() < 0.05) {
        z = torch::randint(options, {1}).item<int64_t>();
      }
      s.options[i * length + t] = z;
      s.observations[i * length + t] = means[z] + 0.7 * torch::randn({3});
    }
  }
  return s;
}

TEST(Posterior, RecoversKnownOptionsOnSyntheticSequences) {
  torch::set_num_threads(1);
  torch::manual_seed(5);
  const int n = 3;
  const torch::Tensor means = torch::randn({n, 3}) * 1.5;
  const Synthetic train = synthetic_sequences(32, 60, means);
  const Synthetic test = synthetic_sequences(16, 60, means);
  Posterior posterior(3, n, PosteriorConfig());
  torch::optim::Adam adam(posterior->parameters(),
                          torch::optim::AdamOptions(1e-2));
  const torch::Tensor prev = previous_options(train.options, train.segments, n);
  for (int epoch = 0; epoch < 40; ++epoch) {
    const torch::Tensor loss = torch::nll_loss(
        posterior->log_probs(train.observations, prev, train.segments),
        train.options);
    adam.zero_grad();
    loss.backward();
    adam.step();
  }
  // On unseen sequences, teacher-forced argmax and free-running samples.
  const torch::Tensor test_prev =
      previous_options(test.options, test.segments, n);
  torch::NoGradGuard no_grad;
  const torch::Tensor guess =
      posterior->log_probs(test.observations, test_prev, test.segments)
          .argmax(-1);
  const double forced =
      guess.eq(test.options).to(torch::kDouble).mean().item<double>();
  EXPECT_GT(forced, 0.95);  // seeds 1-6: 0.974 to 0.994
  const torch::Tensor sampled =
      posterior->sample(test.observations, test.segments);
  const double free_running =
      sampled.eq(test.options).to(torch::kDouble).mean().item<double>();
  EXPECT_GT(free_running, 0.8);  // seeds 1-6: 0.855 to 0.986
}

}  // namespace
}  // namespace hairl
