// The log-space discriminator of (S, Z, Z', A).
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

#include "hairl/nn/discriminator.h"

namespace hairl {
namespace {

TEST(Discriminator, LogSpaceDMatchesTheDirectFormulaAndStaysFinite) {
  const torch::Tensor f = torch::tensor({-3.0, 0.0, 1.5, 4.0}, torch::kDouble);
  const torch::Tensor log_pi =
      torch::tensor({2.0, -1.0, 0.5, -6.0}, torch::kDouble);
  const torch::Tensor direct = f.exp() / (f.exp() + log_pi.exp());
  const torch::Tensor logit = f - log_pi;
  EXPECT_TRUE(torch::allclose(log_d(logit).exp(), direct, 1e-12, 1e-12));
  EXPECT_TRUE(
      torch::allclose(log_one_minus_d(logit).exp(), 1 - direct, 1e-12, 1e-12));
  // The reward log D - log(1 - D) is the logit itself.
  EXPECT_TRUE(torch::allclose(log_d(logit) - log_one_minus_d(logit), logit,
                              1e-9, 1e-9));
  // A density of e^100 (sigma near e^-20 in a few dimensions) or e^-100:
  // in float the direct formula gives inf/inf or 0/0; log space does not.
  const torch::Tensor big_f = torch::tensor({100.0f, -100.0f, 100.0f});
  const torch::Tensor big_log_pi = torch::tensor({100.0f, 100.0f, -100.0f});
  const torch::Tensor naive = big_f.exp() / (big_f.exp() + big_log_pi.exp());
  EXPECT_TRUE(naive.isnan().any().item<bool>());
  const torch::Tensor stable = log_d(big_f - big_log_pi);
  EXPECT_TRUE(stable.isfinite().all().item<bool>());
  EXPECT_NEAR(stable[0].item<double>(), std::log(0.5), 1e-6);
  EXPECT_NEAR(stable[1].item<double>(), -200.0, 1e-3);
  EXPECT_TRUE(
      log_one_minus_d(big_f - big_log_pi).isfinite().all().item<bool>());
}

TEST(Discriminator, HasOneOutputPerOptionPair) {
  torch::manual_seed(0);
  Discriminator d(3, 2, 4, DiscriminatorConfig());
  const torch::Tensor obs = torch::randn({1, 3}).expand({2, 3});
  const torch::Tensor act = torch::randn({1, 2}).expand({2, 2});
  const torch::Tensor f =
      d->forward(obs, torch::tensor({4, 0}), torch::tensor({1, 1}), act);
  EXPECT_NE(f[0].item<double>(), f[1].item<double>());  // pair (4,1) vs (0,1)
  Discriminator flat(3, 2, 0, DiscriminatorConfig());
  EXPECT_EQ(
      flat->forward(obs, torch::tensor({4, 0}), torch::tensor({1, 1}), act)
          .sizes(),
      torch::IntArrayRef({2}));
}

TEST(Discriminator, AStateOnlyOneIgnoresTheAction) {
  torch::manual_seed(0);
  DiscriminatorConfig config;
  config.state_only = true;
  Discriminator d(3, 2, 4, config);
  const torch::Tensor obs = torch::randn({1, 3}).expand({2, 3});
  const torch::Tensor act = torch::randn({2, 2});
  const torch::Tensor f =
      d->forward(obs, torch::tensor({4, 4}), torch::tensor({1, 1}), act);
  EXPECT_EQ(f[0].item<float>(), f[1].item<float>());
  // The options still count.
  EXPECT_NE(
      d->forward(obs, torch::tensor({4, 0}), torch::tensor({1, 1}), act)[1]
          .item<float>(),
      f[1].item<float>());
  Discriminator with_actions(3, 2, 4, DiscriminatorConfig());
  const torch::Tensor g = with_actions->forward(obs, torch::tensor({4, 4}),
                                                torch::tensor({1, 1}), act);
  EXPECT_NE(g[0].item<float>(), g[1].item<float>());
}

// AIRL's shaping gamma h(S') - h(S): h(S') counts 0 where the episode
// ended, and only a shaped discriminator has h (its exported g is forward).
TEST(Discriminator, AShapedOneAddsADiscountedPotentialOfTheSuccessor) {
  torch::manual_seed(0);
  const double gamma = 0.9;
  const torch::Tensor s = torch::randn({4, 3});
  const torch::Tensor next = torch::randn({4, 3});
  const torch::Tensor open = torch::zeros({4}, torch::kBool);
  const torch::Tensor ended = torch::ones({4}, torch::kBool);
  Discriminator plain(3, 2, 4, DiscriminatorConfig());
  EXPECT_THROW(plain->shaping(s, next, open, gamma), std::logic_error);
  DiscriminatorConfig config;
  config.shaped = true;
  Discriminator shaped(3, 2, 4, config);
  EXPECT_EQ(shaped->parameters().size(), plain->parameters().size() + 6);
  // Ended: -h(S). S' = S, open: (gamma - 1) h(S).
  const torch::Tensor minus_h = shaped->shaping(s, next, ended, gamma);
  EXPECT_GT(minus_h.abs().min().item<float>(), 0);
  EXPECT_TRUE(torch::allclose(shaped->shaping(s, s, open, gamma),
                              (1 - gamma) * minus_h, 1e-5, 1e-6));
  // S' elsewhere: gamma h(S') - h(S), h(S') read off another ended row.
  const torch::Tensor minus_next_h = shaped->shaping(next, s, ended, gamma);
  EXPECT_TRUE(torch::allclose(shaped->shaping(s, next, open, gamma),
                              minus_h - gamma * minus_next_h, 1e-5, 1e-6));
  // A mix: each row by its own flag.
  const torch::Tensor mixed = torch::tensor({true, false, true, false});
  EXPECT_TRUE(torch::allclose(
      shaped->shaping(s, next, mixed, gamma),
      torch::where(mixed, minus_h, minus_h - gamma * minus_next_h), 1e-5,
      1e-6));
}

// The best-threshold accuracy against a sweep over every threshold, with
// ties (scores from a few values), and its special cases.
TEST(Discriminator, BestThresholdAccuracyMatchesASweepOverThresholds) {
  torch::manual_seed(3);
  for (int trial = 0; trial < 20; ++trial) {
    const torch::Tensor expert =
        torch::randint(0, 8, {30}, torch::kDouble) + trial % 3;
    const torch::Tensor policy = torch::randint(0, 8, {50}, torch::kDouble);
    double best = 0.5;  // a threshold below every score
    for (const torch::Tensor& t : {expert, policy}) {
      for (int64_t i = 0; i < t.numel(); ++i) {
        const double cut = t[i].item<double>();
        best = std::max(
            best, ((expert > cut).to(torch::kDouble).mean().item<double>() +
                   (policy <= cut).to(torch::kDouble).mean().item<double>()) /
                      2);
      }
    }
    EXPECT_NEAR(best_threshold_accuracy(expert, policy), best, 1e-12);
  }
  const torch::Tensor low = torch::tensor({1.0, 2.0});
  const torch::Tensor high = torch::tensor({3.0, 4.0});
  EXPECT_DOUBLE_EQ(best_threshold_accuracy(high, low), 1.0);
  EXPECT_DOUBLE_EQ(best_threshold_accuracy(high + 100, low + 100), 1.0);
  EXPECT_DOUBLE_EQ(best_threshold_accuracy(low, high), 0.5);  // one direction
  EXPECT_DOUBLE_EQ(best_threshold_accuracy(low, low), 0.5);   // ties: no cut
}

// Sequences whose hidden option switches rarely and shows, noisily, in the
// observation: a posterior that learns them must recover the options.

}  // namespace
}  // namespace hairl
