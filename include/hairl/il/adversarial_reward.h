// The imitation reward of the adversarial algos: a discriminator on
// (S, Z_prev, Z, A) trained on the demos against the policy's rollouts, and
// the policy's per-step reward from it. AIRL and GAIL differ in two small
// places (as in HumanCompatibleAI/imitation): what D's logit takes from the
// network's output f (AIRL: D = exp f / (exp f + pi), so the logit is
// f - log pi; GAIL: f itself), and the reward of a logit.
#pragma once

#include <torch/types.h>

#include <memory>
#include <vector>

#include "hairl/il/progress.h"
#include "hairl/il/trainer_config.h"
#include "hairl/io/reward_checkpoint.h"
#include "hairl/nn/discriminator.h"
#include "hairl/nn/policy.h"
#include "hairl/rl/rollout.h"

namespace torch::optim {
class Adam;
}  // namespace torch::optim

namespace hairl {

class ControlLimits;
class DiscriminatorReplay;
struct DemoBatch;
struct Successors;

class AdversarialReward {
 public:
  // The family `imitation` names (AIRL or GAIL) for `config`'s settings,
  // rewarding `policy`'s rollouts on a model of `limits`. A flat policy's
  // discriminator sees no options.
  static std::unique_ptr<AdversarialReward> make(Imitation imitation,
                                                 const TrainerConfig& config,
                                                 Policy policy,
                                                 const ControlLimits& limits);
  virtual ~AdversarialReward();

  // One discriminator update: `demos` (observations normalised as
  // `demo_normalized`, options `labels`) against `rollout` and, with
  // discriminator_replay, as many samples of earlier rollouts, in
  // minibatches drawn from `generator`; then offers the rollout to the
  // replay. Fills the discriminator's columns of `p` (the policy's accuracy
  // is the rollout's).
  void train(const Rollout& rollout, const DemoBatch& demos,
             const torch::Tensor& demo_normalized, const torch::Tensor& labels,
             at::Generator& generator, TrainerProgress& p);
  // The policy's reward for each rollout step, (T*B).
  torch::Tensor rewards(const Rollout& rollout);
  // The learned reward of the absorbing state (TrainerConfig::absorbing).
  double absorbing_reward() const;

  // The reward as learned so far, as a product of the run (reward.pt) of
  // `algo` on `task` after `training_steps` steps: the discriminator (whose
  // reward is f, or g alone when shaped: the potential is saved with it but
  // not scored), with the policy's observation normaliser, which f sees
  // observations through.
  RewardCheckpoint exported(const std::string& task, const std::string& algo,
                            uint64_t training_steps) const;

  std::vector<torch::Tensor> parameters() const;
  // The discriminator, its optimiser and its replay, for a run's state.
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

 protected:
  AdversarialReward(const TrainerConfig& config, Policy policy,
                    const ControlLimits& limits);
  // What D's logit takes from f for samples the rollout did not draw (the
  // demos', the replay's: log pi evaluated now, of `actions` as sampled and
  // clipped to `executed`; the demos' are both) and for the rollout's
  // (`executed`: its actions clipped); undefined for none.
  virtual torch::Tensor evaluated_policy_term(
      const torch::Tensor& normalized, const torch::Tensor& prev,
      const torch::Tensor& options, const torch::Tensor& actions,
      const torch::Tensor& executed) const = 0;
  virtual torch::Tensor rollout_policy_term(
      const Rollout& rollout, const torch::Tensor& executed) const = 0;
  // The policy's reward for D's logit.
  virtual torch::Tensor reward_of(const torch::Tensor& logit) const = 0;
  // What the exported reward makes of f.
  virtual RewardForm exported_form() const = 0;
  // Whether the policy's reward is made of D's logit (true) or of f alone.
  virtual bool rewards_logit() const { return true; }

  const TrainerConfig config_;
  Policy policy_;
  const ControlLimits& limits_;

 private:
  // The policy's side of a discriminator update: per row what f reads and
  // D's policy term.
  struct PolicySamples;
  // `samples` followed by as many drawn from the replay: normalised now, as
  // the demos are, their log pi now, of the action as sampled.
  PolicySamples with_replayed(PolicySamples samples,
                              at::Generator& generator) const;
  // f of each row: g, plus gamma h(S') - h(S) when shaped (S' the row's
  // successor in `next`, which only a shaped f reads).
  torch::Tensor f(const torch::Tensor& normalized, const Successors& next,
                  const torch::Tensor& prev_option, const torch::Tensor& option,
                  const torch::Tensor& action);

  Discriminator discriminator_{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer_;
  std::unique_ptr<DiscriminatorReplay> replay_;  // null: discriminator_replay 0
};

// AIRL's: the logit f - (tau_H log pi_H + tau log pi_L), its reward the
// logit, sigmoid(logit), softplus(logit) or f alone (airl_reward); its
// exported reward is the same of f alone.
class AirlReward : public AdversarialReward {
 public:
  AirlReward(const TrainerConfig& config, Policy policy,
             const ControlLimits& limits)
      : AdversarialReward(config, std::move(policy), limits) {}

 private:
  torch::Tensor evaluated_policy_term(
      const torch::Tensor& normalized, const torch::Tensor& prev,
      const torch::Tensor& options, const torch::Tensor& actions,
      const torch::Tensor& executed) const override;
  torch::Tensor rollout_policy_term(
      const Rollout& rollout, const torch::Tensor& executed) const override;
  torch::Tensor reward_of(const torch::Tensor& logit) const override;
  RewardForm exported_form() const override;
  bool rewards_logit() const override {
    return config_.airl_reward != AirlRewardForm::kF;
  }
  // tau_H log pi_H + tau log pi_L for samples whose log pi_L of the sampled
  // action is `log_prob_low`; with airl_log_pi "executed", log pi_L is that
  // of the `executed` action under the policy's Gaussian instead.
  torch::Tensor log_pi_term(const torch::Tensor& log_prob_high,
                            const torch::Tensor& log_prob_low,
                            const torch::Tensor& normalized,
                            const torch::Tensor& options,
                            const torch::Tensor& executed) const;
};

// GAIL's: the logit f, its reward (and its exported reward) -log(1 - D).
class GailReward : public AdversarialReward {
 public:
  GailReward(const TrainerConfig& config, Policy policy,
             const ControlLimits& limits)
      : AdversarialReward(config, std::move(policy), limits) {}

 private:
  torch::Tensor evaluated_policy_term(const torch::Tensor&,
                                      const torch::Tensor&,
                                      const torch::Tensor&,
                                      const torch::Tensor&,
                                      const torch::Tensor&) const override {
    return {};
  }
  torch::Tensor rollout_policy_term(const Rollout&,
                                    const torch::Tensor&) const override {
    return {};
  }
  torch::Tensor reward_of(const torch::Tensor& logit) const override;
  RewardForm exported_form() const override { return RewardForm::kSoftplus; }
};

}  // namespace hairl
