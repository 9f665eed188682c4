// The policy interface shared by flat and hierarchical policies.
//
// Every policy is an option policy: pi(Z', A | S, Z) = pi_theta(Z' | S, Z) *
// pi_phi(A | S, Z'), with a critic Q(S, Z). A flat policy is the one-option
// case (pi_theta = 1), so PPO, behaviour cloning, evaluation and deployment
// have one code path. A policy defines three primitives on normalised
// observations; act() and evaluate() are built on them.
#pragma once

#include <torch/nn/module.h>

#include <memory>
#include <string>
#include <vector>

#include "hairl/nn/mlp.h"

namespace hairl {

// "option": the SA hierarchical policy (attention high level, Gaussian low
// level per option); "flat": one MLP Gaussian policy and value;
// "antpush_expert": AntPush's composed expert (nn/antpush_expert.h).
enum class PolicyKind { kOption, kFlat, kAntPushExpert };
const EnumNames<PolicyKind>& enum_names(PolicyKind);
// The low level's log-std: "state", a head on the state (the paper's low
// level); "parameter", one learned vector (the usual PPO expert).
enum class LogStd { kState, kParameter };
const EnumNames<LogStd>& enum_names(LogStd);

struct PolicyConfig {
  PolicyKind kind = PolicyKind::kOption;
  int options = 4;        // N; a flat policy has 1
  int embedding = 40;     // E: width of the option context matrix W_C
  int heads = 1;          // attention heads (must divide E)
  int feed_forward = 50;  // the transformer block's feed-forward width
  // Dropout in the high level's block, active only in gradient steps. The
  // reference uses 0.2 everywhere; 0 keeps PPO's ratios exact.
  double dropout = 0.0;
  std::vector<int> actor_hidden = {64, 64};
  std::vector<int> critic_hidden = {64, 64};
  Activation activation = Activation::kRelu;
  LogStd log_std = LogStd::kState;
  double log_std_init = 0.0;  // the initial log-std (both modes)
  double log_std_min = -20.0;
  double log_std_max = 0.0;
  double mean_limit = 10.0;  // |mean| is clamped to this

  template <class V>
  void visit(V& v) {
    v("kind", kind);
    v("options", options);
    v("embedding", embedding);
    v("heads", heads);
    v("feed_forward", feed_forward);
    v("dropout", dropout);
    v("actor_hidden", actor_hidden);
    v("critic_hidden", critic_hidden);
    v("activation", activation);
    v("log_std", log_std);
    v("log_std_init", log_std_init);
    v("log_std_min", log_std_min);
    v("log_std_max", log_std_max);
    v("mean_limit", mean_limit);
  }
  // Throws std::invalid_argument naming a bad value.
  void validate() const;
};

struct GaussianParams {
  torch::Tensor mean;     // (B, A)
  torch::Tensor log_std;  // (B, A)
};

// Observation statistics as a policy keeps them (running mean and variance
// of the raw observations, and their count), apart from the policy: for
// what must see observations as the policy saw them (a learned reward).
struct ObservationNormalizer {
  torch::Tensor mean, var;  // (D) double
  torch::Tensor count;      // (1) double
  // clamp((obs - mean) / std, -10, 10), float.
  torch::Tensor normalize(const torch::Tensor& observations) const;
};

class PolicyImpl : public torch::nn::Module {
 public:
  PolicyImpl(int observation_size, int action_size, PolicyConfig config);
  ~PolicyImpl() override = default;

  int observation_size() const { return observation_size_; }
  int action_size() const { return action_size_; }
  int num_options() const {
    return config_.kind == PolicyKind::kFlat ? 1 : config_.options;
  }
  // The index of the dummy "no previous option" (Z_0 = N).
  int initial_option() const { return num_options(); }
  const PolicyConfig& config() const { return config_; }
  // Moves the log-std's upper bound (a training schedule; the value is part
  // of config() and so of every checkpoint). Throws std::invalid_argument
  // unless it stays above log_std_min.
  void set_log_std_max(double log_std_max);

  // Observation normalisation with running statistics, part of the
  // policy's state (saved with it): clamp((obs - mean) / std, -10, 10).
  torch::Tensor normalize(const torch::Tensor& observations) const;
  void update_normalizer(const torch::Tensor& observations);
  // A copy of the statistics.
  ObservationNormalizer normalizer() const;

  // log pi_theta(. | S, Z_prev) as logits over the N options, (B, N);
  // prev_option (B, long) may be N, the dummy initial option.
  virtual torch::Tensor option_logits(const torch::Tensor& normalized,
                                      const torch::Tensor& prev_option) = 0;
  // pi_phi(A | S, Z) for option (B, long) in 0..N-1.
  virtual GaussianParams action_distribution(const torch::Tensor& normalized,
                                             const torch::Tensor& option) = 0;
  // Q(S, Z) for every option, (B, N).
  virtual torch::Tensor option_values(const torch::Tensor& normalized) = 0;

  // Parameters by role, for separate optimisers.
  virtual std::vector<torch::Tensor> high_level_parameters() = 0;
  virtual std::vector<torch::Tensor> low_level_parameters() = 0;
  virtual std::vector<torch::Tensor> critic_parameters() = 0;

 protected:
  // The actor's output layout: A means, then A log-stds in "state" mode;
  // A means and the shared `log_std_parameter` in "parameter" mode. Means
  // and log-stds come back clamped.
  GaussianParams gaussian_head(const torch::Tensor& actor_output,
                               const torch::Tensor& log_std_parameter) const;
  int actor_outputs() const {
    return config_.log_std == LogStd::kState ? 2 * action_size_ : action_size_;
  }
  // "parameter" mode: a registered log-std vector at log_std_init. "state"
  // mode: the actor's log-std outputs start near log_std_init (their bias,
  // with small weights), away from the clamp at log_std_max, whose zero
  // gradient would otherwise hold a log-std that starts above it there for
  // good; returns undefined.
  torch::Tensor make_log_std(MlpImpl& actor);

  int observation_size_;
  int action_size_;
  PolicyConfig config_;

 private:
  torch::Tensor obs_mean_, obs_var_, obs_count_;
};
using Policy = std::shared_ptr<PolicyImpl>;

// Dropout off for a scope outside gradient steps; the module's training
// flag comes back as it was when the scope ends (also on an exception). A
// module already in eval mode is not written to, so threads sharing it for
// inference (the rollout slices) can each hold one.
class EvalMode {
 public:
  explicit EvalMode(torch::nn::Module& module)
      : module_(module), was_training_(module.is_training()) {
    if (was_training_) module_.eval();
  }
  ~EvalMode() {
    if (was_training_) module_.train();
  }
  EvalMode(const EvalMode&) = delete;
  EvalMode& operator=(const EvalMode&) = delete;

 private:
  torch::nn::Module& module_;
  bool was_training_;
};

// Builds the policy `config.kind` names.
Policy make_policy(int observation_size, int action_size,
                   const PolicyConfig& config);

// One decision per row. `locked_option` >= 0 forces the low level to that
// option (the high level's probabilities are still reported).
struct PolicyAction {
  torch::Tensor option;         // (B) long
  torch::Tensor action;         // (B, A), unclipped
  torch::Tensor log_prob_high;  // (B) log pi_theta(option | S, Z_prev)
  torch::Tensor log_prob_low;   // (B) log pi_phi(action | S, option)
  torch::Tensor option_probs;   // (B, N)
  torch::Tensor option_values;  // (B, N) Q(S, .)
};
// How act() decides. kSampled: both levels drawn exactly (training).
// kDeterministic: the argmax option and the mean action (the paper's
// evaluation). kSampledOptions: the option drawn, the mean action: an SA
// policy whose switches each have a probability below one half never takes
// them under the argmax and locks into one option; this follows the option
// sequences it was trained on, without the action noise. kArgmaxOptions:
// the argmax option, the action drawn: training rollouts in which the low
// level meets the option sequences of the deterministic policy.
enum class ActMode {
  kSampled,
  kDeterministic,
  kSampledOptions,
  kArgmaxOptions
};
// "sampled", "deterministic", "sampled_options" or "argmax_options".
const char* act_mode_name(ActMode mode);

// Samples exactly from softmax(logits) (inverse CDF) and the Gaussian, or as
// `mode` says. Runs without gradient and with dropout off. Draws from
// `generator`, or from LibTorch's default generator when none is given.
PolicyAction act(PolicyImpl& policy, const torch::Tensor& normalized,
                 const torch::Tensor& prev_option, ActMode mode,
                 int locked_option = -1,
                 c10::optional<at::Generator> generator = c10::nullopt);

// Log-probabilities, entropies and values of given decisions, with
// gradient: what PPO and behaviour cloning optimise.
struct PolicyEvaluation {
  torch::Tensor log_prob_high;  // (B)
  torch::Tensor log_prob_low;   // (B)
  torch::Tensor entropy_high;   // (B)
  torch::Tensor entropy_low;    // (B)
  torch::Tensor option_probs;   // (B, N) pi_theta(. | S, Z_prev)
  torch::Tensor option_values;  // (B, N) Q(S, .)
};
PolicyEvaluation evaluate(PolicyImpl& policy, const torch::Tensor& normalized,
                          const torch::Tensor& prev_option,
                          const torch::Tensor& option,
                          const torch::Tensor& action);
// evaluate()'s two halves, whose gradients reach disjoint parameters: the
// high level's (log_prob_high, entropy_high, option_probs) and the low
// level's with the critic's (log_prob_low, entropy_low, option_values; an
// option policy's low level reads the high level's option context as a
// detached input).
PolicyEvaluation evaluate_high_level(PolicyImpl& policy,
                                     const torch::Tensor& normalized,
                                     const torch::Tensor& prev_option,
                                     const torch::Tensor& option);
PolicyEvaluation evaluate_low_level(PolicyImpl& policy,
                                    const torch::Tensor& normalized,
                                    const torch::Tensor& option,
                                    const torch::Tensor& action);

// log N(action; mean, exp(log_std)) summed over action dimensions.
torch::Tensor gaussian_log_prob(const GaussianParams& params,
                                const torch::Tensor& action);
torch::Tensor gaussian_entropy(const GaussianParams& params);
// log pi of an action executed after clipping to [low, high] (per dimension,
// +-infinity where unlimited): the Gaussian's density inside the range, and
// at a bound the mass of the tail beyond it, where every such action lands.
torch::Tensor clipped_gaussian_log_prob(const GaussianParams& params,
                                        const torch::Tensor& executed,
                                        const torch::Tensor& low,
                                        const torch::Tensor& high);

}  // namespace hairl
