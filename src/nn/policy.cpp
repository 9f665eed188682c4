#include "hairl/nn/policy.h"

#include <torch/torch.h>

#include <cmath>
#include <stdexcept>

#include "hairl/nn/antpush_expert.h"
#include "hairl/nn/flat_policy.h"
#include "hairl/nn/option_policy.h"

namespace hairl {

namespace {
constexpr double kNormalizerEpsilon = 1e-8;
constexpr double kNormalizedClip = 10.0;

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("policy config: " + message);
}

// log N(action; mean, exp(log_std)) per action dimension.
torch::Tensor gaussian_log_density(const GaussianParams& params,
                                   const torch::Tensor& action) {
  const torch::Tensor z = (action - params.mean) * torch::exp(-params.log_std);
  return -0.5 * z.pow(2) - params.log_std - 0.5 * std::log(2 * M_PI);
}
}  // namespace

const EnumNames<PolicyKind>& enum_names(PolicyKind) {
  static const EnumNames<PolicyKind> names = {
      {PolicyKind::kOption, "option"},
      {PolicyKind::kFlat, "flat"},
      {PolicyKind::kAntPushExpert, "antpush_expert"}};
  return names;
}

const EnumNames<LogStd>& enum_names(LogStd) {
  static const EnumNames<LogStd> names = {{LogStd::kState, "state"},
                                          {LogStd::kParameter, "parameter"}};
  return names;
}

void PolicyConfig::validate() const {
  require(options >= 1,
          "options is " + std::to_string(options) + "; expected at least 1");
  require(embedding >= 1 && heads >= 1 && embedding % heads == 0,
          "embedding (" + std::to_string(embedding) +
              ") must be a positive "
              "multiple of heads (" +
              std::to_string(heads) + ")");
  require(feed_forward >= 1, "feed_forward must be positive");
  require(dropout >= 0.0 && dropout < 1.0, "dropout must be in [0, 1)");
  require(!actor_hidden.empty() && !critic_hidden.empty(),
          "actor_hidden and critic_hidden need at least one layer");
  for (int h : actor_hidden) require(h > 0, "hidden widths must be positive");
  for (int h : critic_hidden) require(h > 0, "hidden widths must be positive");
  require(log_std_min < log_std_max, "log_std_min must be below log_std_max");
  require(mean_limit > 0, "mean_limit must be positive");
}

PolicyImpl::PolicyImpl(int observation_size, int action_size,
                       PolicyConfig config)
    : observation_size_(observation_size),
      action_size_(action_size),
      config_(std::move(config)) {
  config_.validate();
  if (observation_size < 1 || action_size < 1) {
    throw std::invalid_argument(
        "a policy needs positive observation and "
        "action sizes");
  }
  // Double precision: the statistics accumulate over millions of steps.
  obs_mean_ = register_buffer("obs_mean",
                              torch::zeros({observation_size}, torch::kDouble));
  obs_var_ = register_buffer("obs_var",
                             torch::ones({observation_size}, torch::kDouble));
  obs_count_ = register_buffer("obs_count", torch::zeros({1}, torch::kDouble));
}

torch::Tensor ObservationNormalizer::normalize(
    const torch::Tensor& observations) const {
  const torch::Tensor std = (var + kNormalizerEpsilon).sqrt();
  return ((observations.to(torch::kDouble) - mean) / std)
      .clamp(-kNormalizedClip, kNormalizedClip)
      .to(torch::kFloat);
}

torch::Tensor PolicyImpl::normalize(const torch::Tensor& observations) const {
  return ObservationNormalizer{obs_mean_, obs_var_, obs_count_}.normalize(
      observations);
}

ObservationNormalizer PolicyImpl::normalizer() const {
  return {obs_mean_.clone(), obs_var_.clone(), obs_count_.clone()};
}

void PolicyImpl::update_normalizer(const torch::Tensor& observations) {
  torch::NoGradGuard no_grad;
  // Chan et al.'s parallel update of mean and variance.
  const torch::Tensor batch =
      observations.to(torch::kDouble).reshape({-1, observation_size_});
  const double n = static_cast<double>(batch.size(0));
  if (n == 0) return;
  const double count = obs_count_.item<double>();
  const torch::Tensor batch_mean = batch.mean(0);
  const torch::Tensor batch_var = batch.var(0, /*unbiased=*/false);
  const double total = count + n;
  const torch::Tensor delta = batch_mean - obs_mean_;
  const torch::Tensor m2 =
      obs_var_ * count + batch_var * n + delta.pow(2) * count * n / total;
  obs_mean_.add_(delta * n / total);
  obs_var_.copy_(m2 / total);
  obs_count_.fill_(total);
}

GaussianParams PolicyImpl::gaussian_head(
    const torch::Tensor& actor_output,
    const torch::Tensor& log_std_parameter) const {
  GaussianParams params;
  if (config_.log_std == LogStd::kState) {
    params.mean = actor_output.narrow(-1, 0, action_size_);
    params.log_std = actor_output.narrow(-1, action_size_, action_size_);
  } else {
    params.mean = actor_output;
    params.log_std = log_std_parameter.expand_as(actor_output);
  }
  params.mean = params.mean.clamp(-config_.mean_limit, config_.mean_limit);
  if (config_.log_std == LogStd::kState) {
    // A soft upper bound: a hard clamp has zero gradient above it, and a
    // head output that drifts there would hold the std at its maximum for
    // good (measured: PPO on a flat learned reward parks it there).
    params.log_std =
        config_.log_std_max -
        torch::nn::functional::softplus(config_.log_std_max - params.log_std);
  }
  params.log_std =
      params.log_std.clamp(config_.log_std_min, config_.log_std_max);
  return params;
}

void PolicyImpl::set_log_std_max(double log_std_max) {
  PolicyConfig changed = config_;
  changed.log_std_max = log_std_max;
  changed.validate();
  config_ = changed;
}

torch::Tensor PolicyImpl::make_log_std(MlpImpl& actor) {
  if (config_.log_std == LogStd::kState) {
    torch::NoGradGuard no_grad;
    torch::nn::Linear& out = actor.output_layer();
    out->bias.narrow(0, action_size_, action_size_).fill_(config_.log_std_init);
    out->weight.narrow(0, action_size_, action_size_).mul_(0.01);
    return {};
  }
  return register_parameter("log_std",
                            torch::full({action_size_}, config_.log_std_init));
}

Policy make_policy(int observation_size, int action_size,
                   const PolicyConfig& config) {
  config.validate();
  switch (config.kind) {
    case PolicyKind::kFlat:
      return std::make_shared<FlatPolicyImpl>(observation_size, action_size,
                                              config);
    case PolicyKind::kAntPushExpert:
      return std::make_shared<AntPushExpertImpl>(observation_size, action_size,
                                                 config);
    case PolicyKind::kOption:
      break;
  }
  return std::make_shared<OptionPolicyImpl>(observation_size, action_size,
                                            config);
}

torch::Tensor gaussian_log_prob(const GaussianParams& params,
                                const torch::Tensor& action) {
  return gaussian_log_density(params, action).sum(-1);
}

torch::Tensor clipped_gaussian_log_prob(const GaussianParams& params,
                                        const torch::Tensor& executed,
                                        const torch::Tensor& low,
                                        const torch::Tensor& high) {
  // log P(A >= high) = log Phi((mean - high) / std), and likewise below; a
  // dimension away from its bound takes 0 there, so that no infinite bound
  // reaches log_ndtr (whose gradient at -inf is NaN).
  const torch::Tensor inv_std = torch::exp(-params.log_std);
  const torch::Tensor at_high = executed >= high;
  const torch::Tensor at_low = executed <= low;
  const torch::Tensor zero = torch::zeros_like(executed);
  const torch::Tensor upper_tail = torch::special::log_ndtr(
      torch::where(at_high, (params.mean - high) * inv_std, zero));
  const torch::Tensor lower_tail = torch::special::log_ndtr(
      torch::where(at_low, (low - params.mean) * inv_std, zero));
  return torch::where(at_high, upper_tail,
                      torch::where(at_low, lower_tail,
                                   gaussian_log_density(params, executed)))
      .sum(-1);
}

torch::Tensor gaussian_entropy(const GaussianParams& params) {
  return (params.log_std + 0.5 * (1.0 + std::log(2 * M_PI))).sum(-1);
}

const char* act_mode_name(ActMode mode) {
  switch (mode) {
    case ActMode::kSampled:
      return "sampled";
    case ActMode::kDeterministic:
      return "deterministic";
    case ActMode::kSampledOptions:
      return "sampled_options";
    case ActMode::kArgmaxOptions:
      return "argmax_options";
  }
  return "";
}

PolicyAction act(PolicyImpl& policy, const torch::Tensor& normalized,
                 const torch::Tensor& prev_option, ActMode mode,
                 int locked_option, c10::optional<at::Generator> generator) {
  torch::NoGradGuard no_grad;
  const EvalMode eval_mode(policy);
  PolicyAction out;
  const torch::Tensor log_probs =
      torch::log_softmax(policy.option_logits(normalized, prev_option), -1);
  out.option_probs = log_probs.exp();
  if (locked_option >= 0) {
    out.option = torch::full({normalized.size(0)}, locked_option, torch::kLong);
  } else if (mode == ActMode::kDeterministic ||
             mode == ActMode::kArgmaxOptions) {
    out.option = log_probs.argmax(-1);
  } else {
    // Exactly softmax(logits), by inverse-CDF sampling (the reference's
    // Gumbel-softmax followed by multinomial sampling is not exact).
    const torch::Tensor u = torch::rand({normalized.size(0), 1}, generator,
                                        out.option_probs.options());
    out.option = (out.option_probs.cumsum(-1) < u)
                     .sum(-1)
                     .clamp_max(out.option_probs.size(-1) - 1);
  }
  out.log_prob_high =
      log_probs.gather(-1, out.option.unsqueeze(-1)).squeeze(-1);
  const GaussianParams gaussian =
      policy.action_distribution(normalized, out.option);
  const bool sample_action =
      mode == ActMode::kSampled || mode == ActMode::kArgmaxOptions;
  out.action =
      !sample_action
          ? gaussian.mean
          : gaussian.mean + gaussian.log_std.exp() *
                                torch::randn(gaussian.mean.sizes(), generator,
                                             gaussian.mean.options());
  out.log_prob_low = gaussian_log_prob(gaussian, out.action);
  return out;
}

PolicyEvaluation evaluate_high_level(PolicyImpl& policy,
                                     const torch::Tensor& normalized,
                                     const torch::Tensor& prev_option,
                                     const torch::Tensor& option) {
  PolicyEvaluation out;
  const torch::Tensor log_probs =
      torch::log_softmax(policy.option_logits(normalized, prev_option), -1);
  out.option_probs = log_probs.exp();
  out.log_prob_high = log_probs.gather(-1, option.unsqueeze(-1)).squeeze(-1);
  out.entropy_high = -(out.option_probs * log_probs).sum(-1);
  return out;
}

PolicyEvaluation evaluate_low_level(PolicyImpl& policy,
                                    const torch::Tensor& normalized,
                                    const torch::Tensor& option,
                                    const torch::Tensor& action) {
  PolicyEvaluation out;
  const GaussianParams gaussian =
      policy.action_distribution(normalized, option);
  out.log_prob_low = gaussian_log_prob(gaussian, action);
  out.entropy_low = gaussian_entropy(gaussian);
  out.option_values = policy.option_values(normalized);
  return out;
}

PolicyEvaluation evaluate(PolicyImpl& policy, const torch::Tensor& normalized,
                          const torch::Tensor& prev_option,
                          const torch::Tensor& option,
                          const torch::Tensor& action) {
  PolicyEvaluation out =
      evaluate_high_level(policy, normalized, prev_option, option);
  const PolicyEvaluation low =
      evaluate_low_level(policy, normalized, option, action);
  out.log_prob_low = low.log_prob_low;
  out.entropy_low = low.entropy_low;
  out.option_values = low.option_values;
  return out;
}

}  // namespace hairl
