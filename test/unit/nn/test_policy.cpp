// The policy networks: attention gradients, batch independence, exact
// option sampling, deterministic mode, dropout, normalisation.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hairl/nn/option_policy.h"
#include "hairl/nn/policy.h"
#include "hairl/nn/threads.h"

namespace hairl {
namespace {

constexpr int kObs = 5, kAct = 2, kOptions = 4;

PolicyConfig small_config(int heads = 2, double dropout = 0.0) {
  PolicyConfig c;
  c.options = kOptions;
  c.embedding = 8;
  c.heads = heads;
  c.feed_forward = 6;
  c.dropout = dropout;
  c.actor_hidden = {16};
  c.critic_hidden = {16};
  return c;
}

TEST(OptionPolicy, AttentionGradientsMatchFiniteDifferences) {
  torch::manual_seed(0);
  auto policy = std::make_shared<OptionPolicyImpl>(kObs, kAct, small_config());
  policy->to(torch::kDouble);
  policy->eval();
  const torch::Tensor obs = torch::randn({3, kObs}, torch::kDouble);
  // Previous options 0 and the dummy only: rows 1..N-1 of W_C then reach the
  // logits through the attention's keys and values alone, where autograd's
  // gradient is the whole derivative (row 0 also feeds the detached query).
  const torch::Tensor prev = torch::tensor({0, 0, kOptions}, torch::kLong);
  const torch::Tensor weights = torch::randn({3, kOptions}, torch::kDouble);
  auto loss = [&] {
    return (policy->option_logits(obs, prev) * weights).sum();
  };

  // Every high-level parameter, W_C included, against central differences.
  policy->zero_grad();
  loss().backward();
  double worst = 0.0;
  int checked = 0;
  torch::NoGradGuard no_grad;
  const std::vector<torch::Tensor> params = policy->high_level_parameters();
  for (const torch::Tensor& p : params) {
    const torch::Tensor grad =
        p.grad().defined() ? p.grad().clone() : torch::zeros_like(p);
    torch::Tensor flat = p.view({-1});
    const bool is_context = p.is_same(policy->option_context());
    const int64_t first = is_context ? p.size(1) : 0;  // skip row 0
    for (int64_t i = first; i < flat.numel();
         i += std::max<int64_t>(1, flat.numel() / 7)) {
      const double saved = flat[i].item<double>();
      const double h = 1e-6;
      flat[i] = saved + h;
      const double up = loss().item<double>();
      flat[i] = saved - h;
      const double down = loss().item<double>();
      flat[i] = saved;
      const double numeric = (up - down) / (2 * h);
      const double analytic = grad.view({-1})[i].item<double>();
      worst = std::max(worst, std::abs(numeric - analytic) /
                                  std::max(1.0, std::abs(numeric)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
  EXPECT_LT(worst, 1e-6);
}

TEST(OptionPolicy, SameFunctionAtBatchOneAndBatch64) {
  torch::manual_seed(1);
  auto policy = make_policy(kObs, kAct, small_config());
  policy->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor obs = torch::randn({64, kObs});
  const torch::Tensor prev =
      torch::randint(0, kOptions + 1, {64}, torch::kLong);
  const torch::Tensor option = torch::randint(0, kOptions, {64}, torch::kLong);
  const torch::Tensor logits = policy->option_logits(obs, prev);
  const GaussianParams gaussian = policy->action_distribution(obs, option);
  for (int i = 0; i < 64; ++i) {
    const torch::Tensor one = obs.narrow(0, i, 1);
    EXPECT_TRUE(
        torch::allclose(policy->option_logits(one, prev.narrow(0, i, 1)),
                        logits.narrow(0, i, 1), 1e-5, 1e-6))
        << "row " << i;
    const GaussianParams g =
        policy->action_distribution(one, option.narrow(0, i, 1));
    EXPECT_TRUE(
        torch::allclose(g.mean, gaussian.mean.narrow(0, i, 1), 1e-5, 1e-6));
  }
}

TEST(OptionPolicy, EveryQueryAttendsToAllOptions) {
  // Changing any one row of W_C changes the logits of every row of a batch:
  // each query sees all N keys (the reference's reshape let each see one).
  torch::manual_seed(2);
  auto policy = std::make_shared<OptionPolicyImpl>(kObs, kAct, small_config());
  policy->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor obs = torch::randn({8, kObs});
  const torch::Tensor prev = torch::zeros({8}, torch::kLong);
  const torch::Tensor before = policy->option_logits(obs, prev);
  for (int k = 1; k < kOptions; ++k) {
    torch::Tensor context = policy->option_context();
    const torch::Tensor saved = context[k].clone();
    context[k] += 0.5;
    const torch::Tensor after = policy->option_logits(obs, prev);
    context[k].copy_(saved);
    const torch::Tensor changed = (after - before).abs().amax(-1) > 1e-6;
    EXPECT_TRUE(changed.all().item<bool>()) << "option row " << k;
  }
}

TEST(OptionPolicy, OptionContextLearnsOnlyThroughAttention) {
  torch::manual_seed(3);
  auto policy = std::make_shared<OptionPolicyImpl>(kObs, kAct, small_config());
  const torch::Tensor obs = torch::randn({4, kObs});
  const torch::Tensor option = torch::tensor({0, 1, 2, 3}, torch::kLong);
  policy->action_distribution(obs, option).mean.sum().backward();
  const torch::Tensor& context = policy->option_context();
  EXPECT_FALSE(context.grad().defined() &&
               context.grad().abs().sum().item<double>() > 0)
      << "the low level must not train W_C";
  policy->option_logits(obs, option).sum().backward();
  EXPECT_GT(context.grad().abs().sum().item<double>(), 0);
}

TEST(OptionPolicy, InitialOptionLogitsCanBeNegative) {
  torch::manual_seed(4);
  auto policy = make_policy(kObs, kAct, small_config());
  torch::NoGradGuard no_grad;
  const torch::Tensor logits = policy->option_logits(
      torch::randn({256, kObs}), torch::full({256}, kOptions, torch::kLong));
  EXPECT_LT(logits.min().item<double>(), 0.0);
}

TEST(Policy, OptionsAreSampledExactlyFromTheSoftmax) {
  torch::manual_seed(5);
  auto policy = make_policy(kObs, kAct, small_config());
  const int draws = 100000;
  const torch::Tensor obs = torch::randn({1, kObs}).expand({draws, kObs});
  const torch::Tensor prev = torch::full({draws}, 1, torch::kLong);
  const PolicyAction a = act(*policy, obs, prev, ActMode::kSampled);
  const torch::Tensor probs = a.option_probs[0].to(torch::kDouble);
  const torch::Tensor counts =
      torch::bincount(a.option, {}, kOptions).to(torch::kDouble);
  const double chi_square =
      ((counts - draws * probs).pow(2) / (draws * probs)).sum().item<double>();
  // chi-square with 3 degrees of freedom: P(> 16.27) = 0.001.
  EXPECT_LT(chi_square, 16.27) << "counts " << counts << " probs " << probs;
  EXPECT_GT(probs.min().item<double>(), 0.01);  // every cell is tested
}

TEST(Policy, DeterministicModeTakesArgmaxOptionAndMeanAction) {
  torch::manual_seed(6);
  auto policy = make_policy(kObs, kAct, small_config());
  const torch::Tensor obs = torch::randn({16, kObs});
  const torch::Tensor prev = torch::full({16}, kOptions, torch::kLong);
  const PolicyAction a = act(*policy, obs, prev, ActMode::kDeterministic);
  EXPECT_TRUE(a.option.equal(a.option_probs.argmax(-1)));
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::allclose(a.action,
                              policy->action_distribution(obs, a.option).mean));
  const PolicyAction locked =
      act(*policy, obs, prev, ActMode::kDeterministic, 2);
  EXPECT_TRUE((locked.option == 2).all().item<bool>());
}

TEST(Policy, SampledOptionsModeDrawsTheOptionAndTakesItsMeanAction) {
  torch::manual_seed(8);
  auto policy = make_policy(kObs, kAct, small_config());
  const int draws = 4000;
  const torch::Tensor obs = torch::randn({1, kObs}).expand({draws, kObs});
  const torch::Tensor prev = torch::full({draws}, 1, torch::kLong);
  const PolicyAction a = act(*policy, obs, prev, ActMode::kSampledOptions);
  // Every option is drawn about as often as its probability says (which
  // the argmax alone would not be).
  ASSERT_LT(a.option_probs[0].max().item<double>(), 0.9);
  const torch::Tensor share =
      torch::bincount(a.option, {}, kOptions).to(torch::kDouble) / draws;
  EXPECT_TRUE(
      torch::allclose(share, a.option_probs[0].to(torch::kDouble), 0, 0.03))
      << share << a.option_probs[0];
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::allclose(a.action,
                              policy->action_distribution(obs, a.option).mean));
}

TEST(Policy, ArgmaxOptionsModeTakesTheArgmaxOptionAndDrawsItsAction) {
  torch::manual_seed(9);
  auto policy = make_policy(kObs, kAct, small_config());
  const torch::Tensor obs = torch::randn({16, kObs});
  const torch::Tensor prev = torch::full({16}, kOptions, torch::kLong);
  const PolicyAction a = act(*policy, obs, prev, ActMode::kArgmaxOptions);
  EXPECT_TRUE(a.option.equal(a.option_probs.argmax(-1)));
  torch::NoGradGuard no_grad;
  const GaussianParams g = policy->action_distribution(obs, a.option);
  // Drawn: off the mean, by about one std per dimension.
  const torch::Tensor z = (a.action - g.mean) / g.log_std.exp();
  EXPECT_GT(z.abs().min().item<double>(), 0.0);
  EXPECT_NEAR(z.pow(2).mean().item<double>(), 1.0, 0.5);
  EXPECT_STREQ(act_mode_name(ActMode::kArgmaxOptions), "argmax_options");
}

TEST(Policy, DropoutIsOffOutsideGradientSteps) {
  torch::manual_seed(7);
  auto policy = make_policy(kObs, kAct, small_config(1, 0.5));
  policy->train();
  const torch::Tensor obs = torch::randn({32, kObs});
  const torch::Tensor prev = torch::zeros({32}, torch::kLong);
  const PolicyAction a = act(*policy, obs, prev, ActMode::kDeterministic);
  const PolicyAction b = act(*policy, obs, prev, ActMode::kDeterministic);
  EXPECT_TRUE(a.option_probs.equal(b.option_probs));
  EXPECT_TRUE(policy->is_training());  // act() restores the mode
  const torch::Tensor option = torch::zeros({32}, torch::kLong);
  const auto e1 = evaluate(*policy, obs, prev, option, a.action);
  const auto e2 = evaluate(*policy, obs, prev, option, a.action);
  EXPECT_FALSE(e1.option_probs.equal(e2.option_probs));  // dropout in training
}

TEST(Policy, LogProbAndEntropyAreTheGaussianOnes) {
  GaussianParams g{torch::tensor({{0.5, -1.0}}),
                   torch::tensor({{0.0, std::log(2.0)}})};
  const torch::Tensor a = torch::tensor({{1.5, 0.0}});
  const double expected =
      -0.5 * 1.0 - 0.5 * std::log(2 * M_PI) +
      (-0.5 * 0.25 - std::log(2.0) - 0.5 * std::log(2 * M_PI));
  EXPECT_NEAR(gaussian_log_prob(g, a).item<double>(), expected, 1e-6);
  EXPECT_NEAR(gaussian_entropy(g).item<double>(),
              2 * 0.5 * (1 + std::log(2 * M_PI)) + std::log(2.0), 1e-6);
}

TEST(Policy, ClippedLogProbIsTheTailMassAtABoundAndTheDensityInside) {
  const torch::Tensor mean = torch::tensor({{0.5, -1.0}, {0.5, -1.0}});
  const torch::Tensor log_std =
      torch::tensor({{0.0, std::log(2.0)}, {0.0, std::log(2.0)}});
  const GaussianParams g{mean.clone().requires_grad_(true), log_std};
  const torch::Tensor executed = torch::tensor({{1.0, -1.0}, {0.2, 0.3}});
  const torch::Tensor low = torch::tensor({-1.0, -1.0});
  const torch::Tensor high = torch::tensor({1.0, 1.0});
  const torch::Tensor lp = clipped_gaussian_log_prob(g, executed, low, high);
  // Row 0: P(A0 >= 1) for N(0.5, 1), and P(A1 <= -1) = 1/2 at its mean.
  const double upper_tail = 0.5 * std::erfc(0.5 / std::sqrt(2.0));
  EXPECT_NEAR(lp[0].item<double>(), std::log(upper_tail) + std::log(0.5), 1e-5);
  // Row 1: inside the range, the Gaussian's density.
  EXPECT_NEAR(lp[1].item<double>(),
              gaussian_log_prob(g, executed)[1].item<double>(), 1e-6);
  // Unlimited dimensions never reach a bound: the density, with a finite
  // gradient.
  const torch::Tensor inf = torch::full({2}, INFINITY);
  const torch::Tensor unlimited =
      clipped_gaussian_log_prob(g, executed, -inf, inf);
  EXPECT_TRUE(torch::allclose(unlimited, gaussian_log_prob(g, executed)));
  unlimited.sum().backward();
  EXPECT_TRUE(torch::isfinite(g.mean.grad()).all().item<bool>());
}

TEST(Policy, FlatPolicyIsTheOneOptionCase) {
  PolicyConfig c = small_config();
  c.kind = PolicyKind::kFlat;
  c.log_std = LogStd::kParameter;
  c.log_std_init = -0.5;
  auto policy = make_policy(kObs, kAct, c);
  EXPECT_EQ(policy->num_options(), 1);
  EXPECT_TRUE(policy->high_level_parameters().empty());
  const torch::Tensor obs = torch::randn({4, kObs});
  const PolicyAction a =
      act(*policy, obs, torch::ones({4}, torch::kLong), ActMode::kSampled);
  EXPECT_TRUE((a.option == 0).all().item<bool>());
  EXPECT_TRUE(torch::allclose(a.log_prob_high, torch::zeros({4})));
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(
      torch::allclose(policy->action_distribution(obs, a.option).log_std,
                      torch::full({4, kAct}, -0.5)));
}

TEST(Policy, NormalizerTracksRunningMeanAndVariance) {
  auto policy = make_policy(3, 1, small_config());
  torch::manual_seed(8);
  const torch::Tensor data = torch::randn({1000, 3}, torch::kDouble) * 3 + 2;
  for (int i = 0; i < 10; ++i)
    policy->update_normalizer(data.narrow(0, 100 * i, 100));
  const torch::Tensor n = policy->normalize(data).to(torch::kDouble);
  EXPECT_LT(n.mean(0).abs().max().item<double>(), 1e-5);
  EXPECT_NEAR(n.var(0, false).mean().item<double>(), 1.0, 1e-4);
  EXPECT_LE(policy->normalize(torch::full({1, 3}, 1e6)).max().item<double>(),
            10.0);
}

}  // namespace
// Both pools follow: LibTorch's, and OpenBLAS's (when it is the BLAS),
// which torch::set_num_threads leaves alone.
TEST(Threads, SetComputeThreadsPinsLibTorchAndOpenBlas) {
  using GetThreads = int (*)();
  const auto blas_threads = reinterpret_cast<GetThreads>(
      dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  for (const int threads : {2, 1}) {
    set_compute_threads(threads);
    EXPECT_EQ(torch::get_num_threads(), threads);
    if (blas_threads) {
      EXPECT_EQ(blas_threads(), threads);
    }
  }
  if (!blas_threads) GTEST_SKIP() << "the BLAS here is not OpenBLAS";
}

}  // namespace hairl
