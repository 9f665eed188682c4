#include "hairl/il/trainer_config.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "hairl/rl/evaluation.h"
#include "hairl/sim/task.h"

namespace hairl {

namespace {
const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> known = {
      {"hairl", true, Imitation::kAirl, true},
      {"option_airl", true, Imitation::kAirl, false},
      {"hgail", true, Imitation::kGail, true},
      {"option_gail", true, Imitation::kGail, false},
      {"gail", false, Imitation::kGail, false},
      {"airl", false, Imitation::kAirl, false},
      {"bc", false, Imitation::kBc, false},
      {"hbc", true, Imitation::kBc, false},
      {"ppo", false, Imitation::kNone, false},
      {"option_ppo", true, Imitation::kNone, false}};
  return known;
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("trainer config: " + message);
}
}  // namespace

const EnumNames<Imitation>& enum_names(Imitation) {
  static const EnumNames<Imitation> names = {{Imitation::kAirl, "airl"},
                                             {Imitation::kGail, "gail"},
                                             {Imitation::kBc, "bc"},
                                             {Imitation::kNone, "none"}};
  return names;
}
const EnumNames<EStep>& enum_names(EStep) {
  static const EnumNames<EStep> names = {{EStep::kViterbi, "viterbi"},
                                         {EStep::kPosterior, "posterior"}};
  return names;
}
const EnumNames<DemoLabels>& enum_names(DemoLabels) {
  static const EnumNames<DemoLabels> names = {{DemoLabels::kUse, "use"},
                                              {DemoLabels::kCheck, "check"}};
  return names;
}
const EnumNames<AirlRewardForm>& enum_names(AirlRewardForm) {
  static const EnumNames<AirlRewardForm> names = {
      {AirlRewardForm::kLogit, "logit"},
      {AirlRewardForm::kD, "d"},
      {AirlRewardForm::kSoftplus, "softplus"},
      {AirlRewardForm::kF, "f"}};
  return names;
}
const EnumNames<AirlLogPi>& enum_names(AirlLogPi) {
  static const EnumNames<AirlLogPi> names = {
      {AirlLogPi::kSampled, "sampled"}, {AirlLogPi::kExecuted, "executed"}};
  return names;
}
const EnumNames<DiscriminatorGate>& enum_names(DiscriminatorGate) {
  static const EnumNames<DiscriminatorGate> names = {
      {DiscriminatorGate::kD, "d"}, {DiscriminatorGate::kDAndF, "d_and_f"}};
  return names;
}

Algorithm algorithm(const std::string& name) {
  for (const Algorithm& a : algorithms()) {
    if (a.name == name) return a;
  }
  std::string names;
  for (const std::string& n : algorithm_names()) {
    names += (names.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown algo '" + name + "'; expected one of " +
                              names);
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const Algorithm& a : algorithms()) names.push_back(a.name);
  return names;
}

void TrainerConfig::validate() const {
  const Algorithm a = algorithm(algo);  // throws for an unknown name
  make_task(task);                      // throws for an unknown task
  require(iterations >= 1, "iterations must be positive");
  // The posterior learns from the policy's rollouts, and BC collects none.
  require(a.imitation != Imitation::kBc || e_step == EStep::kViterbi,
          "e_step 'posterior' needs rollouts to train the posterior on; " +
              algo + " collects none: use e_step 'viterbi'");
  require(a.imitation == Imitation::kNone || reward.empty(),
          "reward '" + reward + "' is for algo ppo or option_ppo; " + algo +
              " learns its own reward from demos: leave reward empty");
  require(a.imitation == Imitation::kNone || !reward_potential,
          "reward_potential is for algo ppo or option_ppo, which train on a "
          "learned reward; " +
              algo + " learns its own: leave it false");
  // The shaped f is AIRL's: D = exp f / (exp f + pi) makes h take up the
  // expert's value; GAIL's logit has no such meaning.
  require(!discriminator.shaped || a.imitation == Imitation::kAirl,
          "discriminator.shaped is AIRL's shaped f; " + algo +
              " has no AIRL discriminator: leave it false");
  require(airl_temperature > 0, "airl_temperature must be positive");
  require(airl_option_temperature >= 0, "airl_option_temperature must be >= 0");
  require(argmax_option_envs >= 0 && argmax_option_envs < ppo.envs,
          "argmax_option_envs is " + std::to_string(argmax_option_envs) +
              "; expected 0 to ppo.envs - 1 (" + std::to_string(ppo.envs - 1) +
              "): the high level learns from the other environments");
  require(log_std_max_drop >= 0 &&
              policy.log_std_max - log_std_max_drop > policy.log_std_min,
          "log_std_max_drop must be >= 0 and keep the bound above "
          "policy.log_std_min");
  require(il_weight >= 0 && di_weight >= 0 && di_entropy >= 0,
          "il_weight, di_weight and di_entropy must be >= 0");
  require(discriminator_every >= 1 && discriminator_epochs >= 1 &&
              discriminator_minibatch >= 1,
          "discriminator_every, _epochs and _minibatch must be positive");
  require(discriminator_max_accuracy > 0.5 && discriminator_max_accuracy <= 1,
          "discriminator_max_accuracy must be in (0.5, 1]");
  require(discriminator_min_epochs >= 0 &&
              discriminator_min_epochs <= discriminator_epochs,
          "discriminator_min_epochs is " +
              std::to_string(discriminator_min_epochs) + "; expected 0 to " +
              "discriminator_epochs (" + std::to_string(discriminator_epochs) +
              ")");
  require(discriminator_replay >= 0,
          "discriminator_replay is " + std::to_string(discriminator_replay) +
              "; expected 0 (none) or the samples to keep");
  require(discriminator_lr > 0 && posterior_lr > 0 && bc_lr > 0,
          "learning rates must be positive");
  require(discriminator_weight_decay >= 0 && gradient_penalty >= 0,
          "discriminator_weight_decay and gradient_penalty must be >= 0");
  require(bc_pretrain_epochs >= 0 && bc_interleave_epochs >= 0,
          "bc_pretrain_epochs and bc_interleave_epochs must be >= 0");
  require(bc_pretrain_after >= 0 &&
              (bc_pretrain_epochs == 0 || bc_pretrain_after < iterations),
          "bc_pretrain_after is " + std::to_string(bc_pretrain_after) +
              "; expected 0 to iterations - 1 (" +
              std::to_string(iterations - 1) + ") for a warm start to run");
  require(posterior_epochs >= 1 && bc_epochs >= 1 && bc_minibatch >= 1,
          "posterior_epochs, bc_epochs and bc_minibatch must be positive");
  require(eval_every >= 1 && eval_episodes >= 1 && final_episodes >= 1 &&
              checkpoint_every >= 1 && threads.count >= 0,
          "eval_every, eval_episodes, final_episodes and checkpoint_every "
          "must be positive, threads auto or positive");
  require(eval_episodes <= kMaxEvaluationEpisodes &&
              final_episodes <= kMaxEvaluationEpisodes,
          "eval_episodes and final_episodes must be at most " +
              std::to_string(kMaxEvaluationEpisodes));
}

TrainerConfig read_trainer_config(const Config& config,
                                  const std::string& task) {
  TrainerConfig trainer;
  std::vector<std::string> known = {"policy", "ppo", "discriminator",
                                    "posterior"};
  detail::KeyCollector keys;
  trainer.visit(keys);
  known.insert(known.end(), keys.keys.begin(), keys.keys.end());
  const auto read = [&trainer](const Config& settings) {
    detail::ConfigReader reader{settings};
    trainer.visit(reader);
    read_config(settings.section("policy"), trainer.policy);
    read_config(settings.section("ppo"), trainer.ppo);
    read_config(settings.section("discriminator"), trainer.discriminator);
    read_config(settings.section("posterior"), trainer.posterior);
  };
  std::vector<std::string> known_with_tasks = known;
  const std::vector<std::string> tasks = task_names();
  known_with_tasks.insert(known_with_tasks.end(), tasks.begin(), tasks.end());
  config.check_keys(known_with_tasks);
  read(config);
  if (!task.empty()) trainer.task = task;
  if (std::find(tasks.begin(), tasks.end(), trainer.task) != tasks.end() &&
      config.has(trainer.task)) {
    const Config overrides = config.section(trainer.task);
    known.erase(std::find(known.begin(), known.end(), "task"));
    overrides.check_keys(known);  // a task's section cannot change the task
    read(overrides);
  }
  trainer.validate();
  return trainer;
}

std::string trainer_config_to_yaml(const TrainerConfig& config) {
  std::string yaml = config_to_yaml(config);
  auto section = [&yaml](const char* name, const std::string& body) {
    yaml += std::string(name) + ":\n";
    std::istringstream lines(body);
    for (std::string line; std::getline(lines, line);) {
      yaml += "  " + line + "\n";
    }
  };
  section("policy", config_to_yaml(config.policy));
  section("ppo", config_to_yaml(config.ppo));
  section("discriminator", config_to_yaml(config.discriminator));
  section("posterior", config_to_yaml(config.posterior));
  return yaml;
}

}  // namespace hairl
