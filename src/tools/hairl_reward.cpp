// hairl_reward: a run's learned reward (RUN/reward.pt) as a product.
//
//   hairl_reward info REWARD.pt
//   hairl_reward eval REWARD.pt BAG [BAG...] [--policy POLICY.pt]
//                [--models DIR]
//
// info says what the reward is: task, sizes, options, the algo that learned
// it, what a step's reward makes of f. eval prints each demo episode's
// learned return beside its true return, and their rank correlation. A
// reward over options takes the episodes' option labels, or decodes them
// (Viterbi) under --policy, by default the policy.pt beside REWARD.pt.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "arguments.h"
#include "hairl/il/learned_reward.h"
#include "hairl/io/checkpoint.h"
#include "hairl/rl/control_limits.h"
#include "hairl/ros/demo_bag.h"
#include "hairl/sim/task.h"

namespace {
constexpr char kUsage[] =
    "usage: hairl_reward info REWARD.pt\n"
    "       hairl_reward eval REWARD.pt BAG [BAG...] "
    "[--policy POLICY.pt] [--models DIR]\n";
int usage() { return hairl::refuse_with_usage(kUsage); }

void info(const std::string& path) {
  const hairl::LearnedReward reward(hairl::load_reward(path));
  const hairl::RewardCheckpoint& r = reward.checkpoint();
  const hairl::DiscriminatorConfig& config = r.discriminator->config();
  const std::string inputs = config.state_only ? "S" : "S, A";
  std::printf(
      "%s: a reward of %s (%d observations, %d actions), learned by "
      "%s over %llu environment steps\n",
      path.c_str(), r.task.c_str(), r.observation_size, r.action_size,
      r.algo.c_str(), static_cast<unsigned long long>(r.training_steps));
  if (r.options() > 0) {
    std::printf("  f(%s, Z, Z') over %d options\n", inputs.c_str(),
                r.options());
  } else {
    std::printf("  f(%s), flat\n", inputs.c_str());
  }
  const char* form = "f (AIRL's disentangled reward)";
  if (r.form == hairl::RewardForm::kSigmoid) {
    form = "sigmoid(f), AIRL's D without the policy's term (airl_reward d)";
  } else if (r.form == hairl::RewardForm::kSoftplus) {
    form =
        "softplus(f) = -log(1 - D) (GAIL's; AIRL's airl_reward softplus "
        "without the policy's term)";
  }
  std::printf("  a step's reward: %s\n", form);
  if (config.shaped) {
    std::printf(
        "  f here is g, of the run's shaped f = g + gamma h(S') - h(S): the "
        "potential h, saved with it, is scored by a PPO run with "
        "reward_potential true only\n");
  }
  std::string hidden;
  for (int h : config.hidden) {
    hidden += (hidden.empty() ? "" : ", ") + std::to_string(h);
  }
  std::printf(
      "  network: hidden [%s], %s; states normalised by the running "
      "statistics of %.0f observations\n",
      hidden.c_str(), hairl::enum_name(config.activation),
      r.normalizer.count.item<double>());
  if (r.absorbing) {
    std::printf(
        "  the absorbing state's reward (after a termination, "
        "discounted by the training run's gamma): %.4f\n",
        reward.absorbing_reward().item<double>());
  } else {
    std::printf("  no absorbing state's reward (termination ends the sum)\n");
  }
}

int eval(const std::string& path, const std::vector<std::string>& bags,
         std::string policy_path, const std::string& models) {
  const hairl::LearnedReward reward(hairl::load_reward(path));
  const hairl::RewardCheckpoint& r = reward.checkpoint();
  const hairl::Demonstrations demos = hairl::load_demo_bags(bags, r.task);
  const std::shared_ptr<const hairl::Task> task = hairl::make_task(r.task);
  const hairl::ModelPtr model =
      hairl::load_model(models + "/" + task->model_file());
  const hairl::ControlLimits limits(*model);
  hairl::PolicyCheckpoint labeller;
  const bool needs_labels = r.options() > 0 && !demos.annotated();
  if (needs_labels) {
    if (policy_path.empty()) {
      policy_path =
          (std::filesystem::path(path).parent_path() / "policy.pt").string();
    }
    labeller = hairl::load_policy(policy_path);
    hairl::check_compatible(labeller, policy_path, r.task, r.observation_size,
                            r.action_size);
    if (labeller.policy->config().kind != hairl::PolicyKind::kOption ||
        labeller.policy->num_options() != r.options()) {
      throw hairl::CheckpointError(
          "policy '" + policy_path + "' has " +
          std::to_string(labeller.policy->num_options()) +
          " option(s); the reward is defined over " +
          std::to_string(r.options()) + ": give the run's own policy.pt");
    }
  }
  const std::vector<hairl::EpisodeScore> scores = hairl::score_episodes(
      reward, demos, limits, needs_labels ? labeller.policy.get() : nullptr);
  std::vector<double> learned, truth;
  std::printf("%-40s %7s %12s %12s\n", "episode", "length", "learned", "true");
  for (const hairl::EpisodeScore& s : scores) {
    std::printf("%-40s %7d %12.2f %12.1f\n", s.source.c_str(), s.length,
                s.learned_return, s.true_return);
    learned.push_back(s.learned_return);
    if (!std::isnan(s.true_return)) truth.push_back(s.true_return);
  }
  std::printf("%zu episodes of %s", scores.size(), r.task.c_str());
  if (needs_labels) {
    std::printf("; options decoded by %s", policy_path.c_str());
  } else if (r.options() > 0) {
    std::printf("; options from the bags' labels");
  }
  if (truth.size() == learned.size()) {
    const double rho = hairl::rank_correlation(learned, truth);
    if (std::isnan(rho)) {
      std::printf(
          "; rank correlation undefined (fewer than 2 episodes, or "
          "constant returns)\n");
    } else {
      std::printf("; rank correlation of learned and true returns: %.3f\n",
                  rho);
    }
  } else {
    std::printf("; %zu of them have no recorded rewards: no rank correlation\n",
                learned.size() - truth.size());
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) {
    return hairl::show_usage(kUsage);
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() < 2) return usage();
  try {
    if (args[0] == "info" && args.size() == 2) {
      info(args[1]);
      return 0;
    }
    if (args[0] != "eval" || args.size() < 3) return usage();
    std::vector<std::string> bags;
    std::string policy, models = HAIRL_MODEL_DIR;
    for (size_t i = 2; i < args.size(); ++i) {
      if (args[i] == "--policy" || args[i] == "--models") {
        if (i + 1 >= args.size()) return usage();
        (args[i] == "--policy" ? policy : models) = args[i + 1];
        ++i;
      } else if (args[i].rfind("--", 0) == 0) {
        std::fprintf(stderr, "unknown option %s\n", args[i].c_str());
        return usage();
      } else {
        bags.push_back(args[i]);
      }
    }
    if (bags.empty()) return usage();
    return eval(args[1], bags, policy, models);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hairl_reward: %s\n", e.what());
    return 1;
  }
}
