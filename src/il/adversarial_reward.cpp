#include "hairl/il/adversarial_reward.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>

#include "hairl/il/demo_batch.h"
#include "hairl/il/discriminator_replay.h"
#include "hairl/il/learned_reward.h"
#include "hairl/il/successors.h"
#include "hairl/nn/optimizer_state.h"
#include "hairl/rl/collector.h"
#include "hairl/rl/segments.h"

namespace hairl {

namespace {
// D's logit for f and the policy's term (none: f itself).
torch::Tensor logit_of(const torch::Tensor& f, const torch::Tensor& term) {
  return term.defined() ? f - term : f;
}

}  // namespace

std::unique_ptr<AdversarialReward> AdversarialReward::make(
    Imitation imitation, const TrainerConfig& config, Policy policy,
    const ControlLimits& limits) {
  switch (imitation) {
    case Imitation::kAirl:
      return std::make_unique<AirlReward>(config, std::move(policy), limits);
    case Imitation::kGail:
      return std::make_unique<GailReward>(config, std::move(policy), limits);
    case Imitation::kBc:
    case Imitation::kNone:
      break;
  }
  throw std::logic_error(std::string(enum_name(imitation)) +
                         " has no adversarial reward");
}

AdversarialReward::AdversarialReward(const TrainerConfig& config, Policy policy,
                                     const ControlLimits& limits)
    : config_(config), policy_(std::move(policy)), limits_(limits) {
  // A flat policy's discriminator sees no options.
  discriminator_ = Discriminator(
      policy_->observation_size(), policy_->action_size(),
      config.policy.kind == PolicyKind::kFlat ? 0 : policy_->num_options(),
      config.discriminator);
  discriminator_->eval();
  optimizer_ = std::make_unique<torch::optim::Adam>(
      discriminator_->parameters(),
      torch::optim::AdamOptions(config.discriminator_lr)
          .weight_decay(config.discriminator_weight_decay));
  if (config.discriminator_replay > 0) {
    replay_ = std::make_unique<DiscriminatorReplay>(config.discriminator_replay,
                                                    policy_->observation_size(),
                                                    policy_->action_size());
  }
}

AdversarialReward::~AdversarialReward() = default;

struct AdversarialReward::PolicySamples {
  torch::Tensor observations;  // normalised
  Successors next;             // only where f is shaped
  torch::Tensor prev_options, options;
  torch::Tensor executed;  // the actions clipped, which D sees
  torch::Tensor term;      // undefined where D's logit is f itself

  int64_t rows() const { return observations.size(0); }
};

AdversarialReward::PolicySamples AdversarialReward::with_replayed(
    PolicySamples samples, at::Generator& generator) const {
  const ReplaySamples replayed = replay_->draw(samples.rows(), generator);
  const torch::Tensor normalized =
      policy_->normalize(replayed.raw_observations);
  samples.observations = torch::cat({samples.observations, normalized});
  if (samples.next.observations.defined()) {
    samples.next = {torch::cat({samples.next.observations,
                                policy_->normalize(replayed.raw_successors)}),
                    torch::cat({samples.next.ended, replayed.ended})};
  }
  samples.prev_options =
      torch::cat({samples.prev_options, replayed.prev_options});
  samples.options = torch::cat({samples.options, replayed.options});
  samples.executed = torch::cat({samples.executed, replayed.executed});
  if (samples.term.defined()) {
    torch::NoGradGuard no_grad;
    samples.term = torch::cat(
        {samples.term, evaluated_policy_term(normalized, replayed.prev_options,
                                             replayed.options, replayed.actions,
                                             replayed.executed)});
  }
  return samples;
}

void AdversarialReward::train(const Rollout& rollout, const DemoBatch& demos,
                              const torch::Tensor& demo_normalized,
                              const torch::Tensor& labels,
                              at::Generator& generator, TrainerProgress& p) {
  const torch::Tensor demo_prev =
      previous_options(labels, demos.segments, policy_->initial_option());
  // Successors only where f is shaped.
  const bool shaped = config_.discriminator.shaped;
  const Successors demo_successor =
      shaped ? demo_successors(demo_normalized, demos.segments,
                               demos.episode_terminated)
             : Successors{};
  const Successors policy_successor =
      shaped ? rollout_successors(rollout) : Successors{};
  // The discriminator sees the executed actions.
  const torch::Tensor policy_actions = limits_.clip(rollout.actions);
  const torch::Tensor& demo_actions = demos.actions;
  torch::Tensor demo_term, policy_term;
  {
    torch::NoGradGuard no_grad;
    demo_term = evaluated_policy_term(demo_normalized, demo_prev, labels,
                                      demo_actions, demo_actions);
    policy_term = rollout_policy_term(rollout, policy_actions);
  }
  // The policy's side of the training samples: the rollout's, and with
  // the replay as many of earlier rollouts'.
  PolicySamples train{rollout.observations, policy_successor,
                      rollout.prev_options, rollout.options,
                      policy_actions,       policy_term};
  if (replay_) train = with_replayed(std::move(train), generator);
  const auto rows_of = [](const torch::Tensor& term, const torch::Tensor& i) {
    return term.defined() ? term.index_select(0, i) : term;
  };
  // An epoch takes the rollout's count of policy samples (a random share of
  // rollout and replay together): the replay changes what D sees, not how
  // many steps it takes.
  const int64_t policy_rows = rollout.observations.size(0);
  const int64_t demo_rows = demo_normalized.size(0);
  // Absorbing states weigh as often as terminations occur per step.
  const double policy_absorbing =
      rollout.terminated.sum().item<double>() / policy_rows;
  const double demo_absorbing =
      static_cast<double>(demos.terminations()) / demo_rows;
  // The shares of this update's samples, expert and policy, that D tells
  // apart, and f's own best-threshold accuracy (what f adds to log pi).
  struct Accuracy {
    double expert = NAN, policy = NAN, f = NAN;
  };
  const auto accuracy = [&] {
    torch::NoGradGuard no_grad;
    const torch::Tensor expert_f =
        f(demo_normalized, demo_successor, demo_prev, labels, demo_actions);
    const torch::Tensor policy_f =
        f(rollout.observations, policy_successor, rollout.prev_options,
          rollout.options, policy_actions);
    const torch::Tensor expert_logit = logit_of(expert_f, demo_term);
    const torch::Tensor policy_logit = logit_of(policy_f, policy_term);
    return Accuracy{(expert_logit > 0).to(torch::kDouble).mean().item<double>(),
                    (policy_logit < 0).to(torch::kDouble).mean().item<double>(),
                    best_threshold_accuracy(expert_f, policy_f)};
  };
  const auto gate_value = [&](const Accuracy& a) {
    const double d = (a.expert + a.policy) / 2;
    return config_.discriminator_gate == DiscriminatorGate::kDAndF
               ? std::min(d, a.f)
               : d;
  };
  // Gated, the accuracy is measured before each epoch; the last measure is
  // the update's result.
  const bool gated = config_.discriminator_max_accuracy < 1;
  Accuracy shares;
  if (gated) shares = accuracy();
  const int64_t batch = config_.discriminator_minibatch;
  discriminator_->train();
  double loss_sum = 0;
  int batches = 0;
  for (int epoch = 0; epoch < config_.discriminator_epochs; ++epoch) {
    if (gated && epoch >= config_.discriminator_min_epochs &&
        gate_value(shares) >= config_.discriminator_max_accuracy) {
      break;
    }
    loss_sum = 0;  // the last epoch's mean is reported
    batches = 0;
    const torch::Tensor policy_order =
        torch::randperm(train.rows(), generator, torch::kLong)
            .narrow(0, 0, policy_rows);
    torch::Tensor demo_order =
        torch::randperm(demo_rows, generator, torch::kLong);
    int64_t demo_next = 0;
    for (int64_t start = 0; start < policy_rows; start += batch) {
      const int64_t size = std::min(batch, policy_rows - start);
      const torch::Tensor pi = policy_order.narrow(0, start, size);
      // Expert rows cycle through their own shuffled order.
      std::vector<torch::Tensor> parts;
      for (int64_t need = size; need > 0;) {
        if (demo_next == demo_rows) {
          demo_order = torch::randperm(demo_rows, generator, torch::kLong);
          demo_next = 0;
        }
        const int64_t take = std::min(need, demo_rows - demo_next);
        parts.push_back(demo_order.narrow(0, demo_next, take));
        demo_next += take;
        need -= take;
      }
      const torch::Tensor ei = torch::cat(parts);
      torch::Tensor expert_obs = demo_normalized.index_select(0, ei);
      torch::Tensor expert_act = demo_actions.index_select(0, ei);
      Successors expert_next = demo_successor.select(ei);
      const bool penalise = config_.gradient_penalty > 0;
      // The penalty is on every input of f: S, A unless state-only, and S'
      // when shaped (else g and h could grow steep gradients in S that
      // cancel, leaving g, the exported reward, sharp).
      const bool penalise_actions = !config_.discriminator.state_only;
      std::vector<torch::Tensor> inputs;
      if (penalise) {
        inputs.push_back(expert_obs.requires_grad_(true));
        if (penalise_actions) inputs.push_back(expert_act.requires_grad_(true));
        if (shaped) {
          inputs.push_back(expert_next.observations.requires_grad_(true));
        }
      }
      const torch::Tensor expert_f =
          f(expert_obs, expert_next, demo_prev.index_select(0, ei),
            labels.index_select(0, ei), expert_act);
      const torch::Tensor policy_f =
          f(train.observations.index_select(0, pi), train.next.select(pi),
            train.prev_options.index_select(0, pi),
            train.options.index_select(0, pi),
            train.executed.index_select(0, pi));
      const torch::Tensor expert_logit =
          logit_of(expert_f, rows_of(demo_term, ei));
      const torch::Tensor policy_logit =
          logit_of(policy_f, rows_of(train.term, pi));
      torch::Tensor loss =
          -log_d(expert_logit).mean() - log_one_minus_d(policy_logit).mean();
      if (config_.absorbing) {
        const torch::Tensor absorbing_f = discriminator_->absorbing();
        loss = loss - demo_absorbing * log_d(absorbing_f) -
               policy_absorbing * log_one_minus_d(absorbing_f);
      }
      if (penalise) {
        // Zero-centred penalty on the expert samples' input gradient.
        const auto grads =
            torch::autograd::grad({expert_f.sum()}, inputs, {}, true, true);
        torch::Tensor squared = grads[0].pow(2).sum(-1);
        for (size_t i = 1; i < grads.size(); ++i) {
          squared = squared + grads[i].pow(2).sum(-1);
        }
        loss = loss + config_.gradient_penalty * squared.mean();
      }
      optimizer_->zero_grad();
      loss.backward();
      optimizer_->step();
      loss_sum += loss.item<double>();
      ++batches;
    }
    if (gated) shares = accuracy();
  }
  discriminator_->eval();
  if (!gated) shares = accuracy();
  // Offered after the draw and the epochs: no update trains on its own
  // rollout twice.
  if (replay_) replay_->offer(rollout, policy_actions, generator);
  p.discriminator_loss = batches > 0 ? loss_sum / batches : NAN;
  p.expert_accuracy = shares.expert;
  p.policy_accuracy = shares.policy;
  p.f_accuracy = shares.f;
}

torch::Tensor AdversarialReward::rewards(const Rollout& rollout) {
  torch::NoGradGuard no_grad;
  const torch::Tensor executed = limits_.clip(rollout.actions);
  const Successors next =
      config_.discriminator.shaped ? rollout_successors(rollout) : Successors{};
  const torch::Tensor rollout_f =
      f(rollout.observations, next, rollout.prev_options, rollout.options,
        executed);
  // f alone (airl_reward f) leaves out the policy's term.
  torch::Tensor rewards = reward_of(
      rewards_logit()
          ? logit_of(rollout_f, rollout_policy_term(rollout, executed))
          : rollout_f);
  if (config_.absorbing) {
    rewards = with_absorbing(rewards, rollout.terminated, config_.ppo.gamma,
                             reward_of(discriminator_->absorbing()));
  }
  return rewards;
}

torch::Tensor AdversarialReward::f(const torch::Tensor& normalized,
                                   const Successors& next,
                                   const torch::Tensor& prev_option,
                                   const torch::Tensor& option,
                                   const torch::Tensor& action) {
  const torch::Tensor g =
      discriminator_->forward(normalized, prev_option, option, action);
  if (!config_.discriminator.shaped) return g;
  return g + discriminator_->shaping(normalized, next.observations, next.ended,
                                     config_.ppo.gamma);
}

double AdversarialReward::absorbing_reward() const {
  torch::NoGradGuard no_grad;
  return reward_of(discriminator_->absorbing()).item<double>();
}

RewardCheckpoint AdversarialReward::exported(const std::string& task,
                                             const std::string& algo,
                                             uint64_t training_steps) const {
  RewardCheckpoint reward;
  reward.task = task;
  reward.algo = algo;
  reward.form = exported_form();
  reward.observation_size = policy_->observation_size();
  reward.action_size = policy_->action_size();
  reward.absorbing = config_.absorbing;
  reward.training_steps = training_steps;
  reward.discriminator = discriminator_;
  reward.normalizer = policy_->normalizer();
  return reward;
}

std::vector<torch::Tensor> AdversarialReward::parameters() const {
  return discriminator_->parameters();
}

void AdversarialReward::save(torch::serialize::OutputArchive& archive) const {
  torch::serialize::OutputArchive module;
  discriminator_->save(module);
  archive.write("discriminator", module);
  save_optimizer(archive, "discriminator_optimizer", *optimizer_);
  if (replay_) replay_->save(archive);
}

void AdversarialReward::load(torch::serialize::InputArchive& archive) {
  torch::serialize::InputArchive module;
  archive.read("discriminator", module);
  discriminator_->load(module);
  load_optimizer(archive, "discriminator_optimizer", *optimizer_);
  if (replay_) replay_->load(archive);
  discriminator_->eval();
}

torch::Tensor AirlReward::evaluated_policy_term(
    const torch::Tensor& normalized, const torch::Tensor& prev,
    const torch::Tensor& options, const torch::Tensor& actions,
    const torch::Tensor& executed) const {
  const PolicyEvaluation ev =
      hairl::evaluate(*policy_, normalized, prev, options, actions);
  return log_pi_term(ev.log_prob_high, ev.log_prob_low, normalized, options,
                     executed);
}

torch::Tensor AirlReward::rollout_policy_term(
    const Rollout& rollout, const torch::Tensor& executed) const {
  return log_pi_term(rollout.log_prob_high, rollout.log_prob_low,
                     rollout.observations, rollout.options, executed);
}

torch::Tensor AirlReward::log_pi_term(const torch::Tensor& log_prob_high,
                                      const torch::Tensor& log_prob_low,
                                      const torch::Tensor& normalized,
                                      const torch::Tensor& options,
                                      const torch::Tensor& executed) const {
  torch::Tensor low = log_prob_low;
  if (config_.airl_log_pi == AirlLogPi::kExecuted) {
    torch::NoGradGuard no_grad;
    const EvalMode eval_mode(*policy_);
    low = clipped_gaussian_log_prob(
        policy_->action_distribution(normalized, options), executed,
        limits_.low(), limits_.high());
  }
  return config_.airl_option_temperature * log_prob_high +
         config_.airl_temperature * low;
}

torch::Tensor AirlReward::reward_of(const torch::Tensor& logit) const {
  switch (config_.airl_reward) {
    case AirlRewardForm::kLogit:
      return logit;
    case AirlRewardForm::kSoftplus:
      // -log(1 - D) = softplus(logit): positive like D, unbounded above.
      return torch::softplus(logit);
    case AirlRewardForm::kF:
      // rewards() and absorbing_reward() pass f itself.
      return logit;
    case AirlRewardForm::kD:
      break;
  }
  return torch::sigmoid(logit);
}

RewardForm AirlReward::exported_form() const {
  switch (config_.airl_reward) {
    case AirlRewardForm::kD:
      return RewardForm::kSigmoid;
    case AirlRewardForm::kSoftplus:
      return RewardForm::kSoftplus;
    case AirlRewardForm::kLogit:
    case AirlRewardForm::kF:
      break;
  }
  return RewardForm::kF;
}

torch::Tensor GailReward::reward_of(const torch::Tensor& logit) const {
  return reward_of_f(RewardForm::kSoftplus, logit);  // -log(1 - D)
}

}  // namespace hairl
