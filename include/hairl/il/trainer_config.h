// A run's configuration (config/hairl.yaml) and what its `algo` names.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hairl/core/config.h"
#include "hairl/nn/discriminator.h"
#include "hairl/nn/policy.h"
#include "hairl/nn/posterior.h"
#include "hairl/rl/ppo.h"

namespace hairl {

// How an algo imitates: an adversarial reward (AIRL's or GAIL's) or
// behaviour cloning; or not at all: reinforcement learning on a reward
// learned before (TrainerConfig::reward).
enum class Imitation { kAirl, kGail, kBc, kNone };
const EnumNames<Imitation>& enum_names(Imitation);

// What an `algo` name means.
struct Algorithm {
  std::string name;
  bool hierarchical = true;  // the option policy; else the flat one
  Imitation imitation = Imitation::kAirl;
  bool directed_info = false;  // the posterior bonus and its training
};
// Throws std::invalid_argument listing the known names.
Algorithm algorithm(const std::string& name);
std::vector<std::string> algorithm_names();

// How the demos get their options: Viterbi decoding under the policy, or
// samples of the posterior (il/estep.h).
enum class EStep { kViterbi, kPosterior };
const EnumNames<EStep>& enum_names(EStep);
// Annotated demos: train on their labels, or label them as unannotated ones
// and score the E-step against them.
enum class DemoLabels { kUse, kCheck };
const EnumNames<DemoLabels>& enum_names(DemoLabels);
// The policy's AIRL reward for the logit f - log pi: the logit itself,
// D = sigmoid(logit), or softplus(logit) = -log(1 - D); or f alone, AIRL's
// disentangled reward, without the policy's -log pi.
enum class AirlRewardForm { kLogit, kD, kSoftplus, kF };
const EnumNames<AirlRewardForm>& enum_names(AirlRewardForm);
// The low level's log pi in AIRL's D (TrainerConfig::airl_log_pi).
enum class AirlLogPi { kSampled, kExecuted };
const EnumNames<AirlLogPi>& enum_names(AirlLogPi);
// What the discriminator's accuracy gate measures
// (TrainerConfig::discriminator_gate).
enum class DiscriminatorGate { kD, kDAndF };
const EnumNames<DiscriminatorGate>& enum_names(DiscriminatorGate);

struct TrainerConfig {
  std::string task = "hopper";
  std::string algo = "hairl";
  uint64_t seed = 0;
  int iterations = 2000;
  // Whole demo episodes, shuffled by seed, until this many steps (0: all).
  uint64_t demo_steps = 1000;
  // The learned reward (a run's reward.pt) that algo ppo or option_ppo
  // trains on, without demos; empty for the other algos.
  std::string reward;
  // With a shaped reward: pay the form of its whole f = g + gamma h(S') -
  // h(S), the potential learned with g included (it was learned under the
  // source's dynamics), rather than g alone.
  bool reward_potential = false;
  EStep e_step = EStep::kViterbi;
  // Demos annotated with options: "use" trains on their labels (no E-step);
  // "check" runs the E-step as on unannotated demos and scores its labels
  // against them (option_agreement).
  DemoLabels demo_labels = DemoLabels::kUse;
  double il_weight = 1.0;    // alpha_2: the imitation reward's weight
  double di_weight = 1e-4;   // alpha_1: the posterior bonus's weight
  double di_entropy = 1e-4;  // the high level's entropy bonus (with DI)
  AirlRewardForm airl_reward = AirlRewardForm::kD;  // config/hairl.yaml
  // tau in D = exp f / (exp f + pi^tau): the weight of the policy's
  // entropy in AIRL's reward f - tau log pi (the paper: 1).
  double airl_temperature = 0.1;
  // The same weight for the high level's log pi (the option choice's
  // entropy); 0: the reward does not pay for uncertain option choices.
  double airl_option_temperature = 1.0;
  // The low level's log pi in AIRL's D and reward: "sampled", the density of
  // the sampled action (of the clipped one for the demos, as the reference);
  // "executed", the likelihood of the executed (clipped) action for both.
  AirlLogPi airl_log_pi = AirlLogPi::kSampled;
  // The low level's log-std bound falls linearly by this much over the run,
  // from policy.log_std_max (0: fixed). AIRL's -log pi term holds the std
  // at its bound, so the bound is the exploration schedule.
  double log_std_max_drop = 1.0;
  // Environments (of ppo.envs) whose rollouts take the argmax option, with
  // sampled actions: the low level learns the deterministic policy's option
  // sequences; the high level learns from the others only.
  int argmax_option_envs = 0;
  // Learn the reward of the absorbing state after a termination (DAC);
  // false: ending an episode is worth nothing more (the reference).
  bool absorbing = false;
  int discriminator_every = 3;
  int discriminator_epochs = 10;
  // An update stops before an epoch once the discriminator tells this share of
  // its samples apart (the mean of expert and policy accuracy); 1: never.
  double discriminator_max_accuracy = 0.8;
  // What the gate above measures: "d", D's accuracy; "d_and_f", the lower of
  // D's and f's own best-threshold accuracy. AIRL's D = exp f / (exp f + pi)
  // can tell the samples apart by log pi alone, with f learning nothing.
  DiscriminatorGate discriminator_gate = DiscriminatorGate::kD;
  // Epochs every update runs whatever the accuracy (the gate above stops
  // only the later ones).
  int discriminator_min_epochs = 0;
  // Policy samples of earlier updates kept for the later ones (a uniform
  // sample of every rollout step so far; il/discriminator_replay.h): each
  // update draws as many as its rollout has steps, and its epochs take
  // their policy samples from the two together. 0: none.
  int discriminator_replay = 0;
  int discriminator_minibatch = 256;
  double discriminator_lr = 1e-3;
  double discriminator_weight_decay = 3e-5;
  double gradient_penalty = 10.0;
  int posterior_epochs = 1;
  double posterior_lr = 1e-3;
  int bc_epochs = 10;
  int bc_minibatch = 256;
  double bc_lr = 1e-3;
  // Behaviour-cloning epochs of the warm start (before adversarial training,
  // or after bc_pretrain_after iterations of it).
  int bc_pretrain_epochs = 20;
  // Iterations of adversarial training before the warm start (0: it comes
  // first), so that the discriminator has seen the fresh policy's behaviour.
  int bc_pretrain_after = 0;
  // false: the warm start fits the low level's means only, leaving its std
  // where it starts (config/hairl.yaml says why).
  bool bc_pretrain_fits_std = true;
  // Behaviour-cloning epochs over the demos after every PPO update of an
  // adversarial algo (means only; the E-step's labels); 0: none (the paper).
  int bc_interleave_epochs = 0;
  int eval_every = 5;
  int eval_episodes = 8;
  // Deterministic episodes of the final evaluation (result.yaml).
  int final_episodes = 20;
  int checkpoint_every = 10;
  // Threads rolling out the environment slices (ppo.slice_envs; the updates
  // stay on one: see nn/threads.h); results do not depend on it.
  ThreadCount threads;  // auto: every core
  PolicyConfig policy;
  PpoConfig ppo;
  DiscriminatorConfig discriminator;
  PosteriorConfig posterior;

  // The defaults are config/hairl.yaml's (a test holds them equal), so a
  // partial YAML file changes only what it names. Where the trainer's policy
  // and PPO settings differ from those structs' own (config/hairl.yaml says
  // why), they are set here.
  TrainerConfig() {
    policy.log_std_init = -0.5;
    policy.log_std_max = -1.0;
    ppo.lr_high = ppo.lr_low = ppo.lr_critic = 1e-4;
  }

  template <class V>
  void visit(V& v) {
    v("task", task);
    v("algo", algo);
    v("seed", seed);
    v("iterations", iterations);
    v("demo_steps", demo_steps);
    v("reward", reward);
    v("reward_potential", reward_potential);
    v("e_step", e_step);
    v("demo_labels", demo_labels);
    v("il_weight", il_weight);
    v("di_weight", di_weight);
    v("di_entropy", di_entropy);
    v("airl_reward", airl_reward);
    v("airl_temperature", airl_temperature);
    v("airl_option_temperature", airl_option_temperature);
    v("airl_log_pi", airl_log_pi);
    v("argmax_option_envs", argmax_option_envs);
    v("absorbing", absorbing);
    v("log_std_max_drop", log_std_max_drop);
    v("discriminator_every", discriminator_every);
    v("discriminator_epochs", discriminator_epochs);
    v("discriminator_max_accuracy", discriminator_max_accuracy);
    v("discriminator_gate", discriminator_gate);
    v("discriminator_min_epochs", discriminator_min_epochs);
    v("discriminator_replay", discriminator_replay);
    v("discriminator_minibatch", discriminator_minibatch);
    v("discriminator_lr", discriminator_lr);
    v("discriminator_weight_decay", discriminator_weight_decay);
    v("gradient_penalty", gradient_penalty);
    v("posterior_epochs", posterior_epochs);
    v("posterior_lr", posterior_lr);
    v("bc_epochs", bc_epochs);
    v("bc_minibatch", bc_minibatch);
    v("bc_lr", bc_lr);
    v("bc_pretrain_epochs", bc_pretrain_epochs);
    v("bc_pretrain_after", bc_pretrain_after);
    v("bc_pretrain_fits_std", bc_pretrain_fits_std);
    v("bc_interleave_epochs", bc_interleave_epochs);
    v("eval_every", eval_every);
    v("eval_episodes", eval_episodes);
    v("final_episodes", final_episodes);
    v("checkpoint_every", checkpoint_every);
    v("threads", threads);
  }
  void validate() const;
};

// Reads the top-level keys and the policy, ppo, discriminator and posterior
// sections, then the section named after the task (`task`, or the file's
// `task` when empty), whose settings override those for that task only:
//
//   walker2d:
//     bc_pretrain_fits_std: false
//
// Unknown keys and bad values are refused, naming them.
TrainerConfig read_trainer_config(const Config& config,
                                  const std::string& task = "");
std::string trainer_config_to_yaml(const TrainerConfig& config);

}  // namespace hairl
