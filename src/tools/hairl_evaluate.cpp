// hairl_evaluate: a policy checkpoint's return on its task, without ROS
// running (the same evaluation as trainer_node's ~evaluate).
//
//   hairl_evaluate POLICY.pt [--episodes N] [--seed N]
//                  [--sampled | --sampled-options] [--bag OUT.bag]
//                  [--task T] [--models DIR]
//
// --task evaluates on a variant of the policy's task (changed dynamics:
// hopper_heavy_torso for a hopper policy).
// Deterministic (argmax option, mean action) unless --sampled (both levels
// sampled) or --sampled-options (options sampled, mean actions). Prints each
// episode's return and length, then mean +- std, min and max.
#include <cmath>
#include <cstdio>
#include <string>

#include "arguments.h"
#include "hairl/rl/evaluation.h"
#include "hairl/ros/demo_bag.h"

namespace {
constexpr char kUsage[] =
    "usage: hairl_evaluate POLICY.pt [--episodes N] [--seed N] "
    "[--sampled | --sampled-options] [--bag OUT.bag] [--task T] "
    "[--models DIR]\n";
int usage() { return hairl::refuse_with_usage(kUsage); }
}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) {
    return hairl::show_usage(kUsage);
  }
  if (argc < 2) return usage();
  const std::string path = argv[1];
  int64_t episodes = 20;
  uint64_t seed = 0;
  hairl::ActMode mode = hairl::ActMode::kDeterministic;
  std::string bag, task, models = HAIRL_MODEL_DIR;
  try {
    for (int i = 2; i < argc; ++i) {
      const std::string flag = argv[i];
      if (flag == "--sampled" || flag == "--sampled-options") {
        mode = flag == "--sampled" ? hairl::ActMode::kSampled
                                   : hairl::ActMode::kSampledOptions;
        continue;
      }
      if (i + 1 >= argc) return usage();
      const std::string value = argv[++i];
      if (flag == "--episodes") {
        episodes = hairl::integer_argument(flag, value, 1);
      } else if (flag == "--seed") {
        seed = hairl::integer_argument(flag, value);
      } else if (flag == "--bag") {
        bag = value;
      } else if (flag == "--task") {
        task = value;
      } else if (flag == "--models") {
        models = value;
      } else {
        std::fprintf(stderr, "unknown option %s\n", flag.c_str());
        return usage();
      }
    }
    const hairl::CheckpointEvaluation evaluation = hairl::evaluate_checkpoint(
        path, models, episodes, seed, mode, !bag.empty(), {}, task);
    const hairl::EpisodeStats& stats = evaluation.stats;
    for (size_t i = 0; i < stats.returns.size(); ++i) {
      std::printf("episode %3zu  return %8.1f  length %4d%s\n", i,
                  stats.returns[i], stats.lengths[i],
                  stats.successes[i] ? "  success" : "");
    }
    std::printf("%lld %s episodes of %s%s: %.1f +- %.1f (min %.1f, max %.1f)",
                static_cast<long long>(episodes), hairl::act_mode_name(mode),
                path.c_str(), task.empty() ? "" : (" on " + task).c_str(),
                stats.mean(), stats.std(), stats.min(), stats.max());
    if (evaluation.has_goal) {
      std::printf("; success rate %.1f %%", 100.0 * stats.success_rate());
    }
    if (!std::isnan(stats.option_agreement)) {
      std::printf("; options match the task's stages on %.1f %% of steps",
                  100.0 * stats.option_agreement);
    }
    std::printf("\n");
    if (!bag.empty()) {
      hairl::write_demo_bag(bag, evaluation.episodes, evaluation.control_period,
                            "evaluation of " + path);
      std::printf("episodes in %s\n", bag.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hairl_evaluate: %s\n", e.what());
    return 1;
  }
  return 0;
}
