// train_expert: trains a PPO expert on a task's true reward.
//
//   train_expert CONFIG.yaml OUTPUT_DIR [--models DIR] [--seed N] [--steps N]
//                [--threads N|auto]
//
// Writes OUTPUT_DIR/expert.pt (the best evaluated policy), last.pt,
// metrics.csv and, at the end, result.yaml (the final evaluation), printing
// one line per iteration. state.pt, written after every evaluation, lets a
// stopped run go on: run the same command again.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "arguments.h"
#include "hairl/rl/expert_training.h"

namespace {
constexpr char kUsage[] =
    "usage: train_expert CONFIG.yaml OUTPUT_DIR [--models DIR] "
    "[--seed N] [--steps N] [--threads N|auto]\n";
int usage() { return hairl::refuse_with_usage(kUsage); }
}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) {
    return hairl::show_usage(kUsage);
  }
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("__", 0) == 0) continue;  // roslaunch's __name:= and __log:=
    args.push_back(arg);
  }
  if (args.size() < 2) return usage();
  std::string models = HAIRL_MODEL_DIR;
  try {
    hairl::ExpertConfig config =
        hairl::read_expert_config(hairl::Config::from_file(args[0]));
    for (size_t i = 2; i < args.size(); i += 2) {
      if (i + 1 >= args.size()) return usage();
      if (args[i] == "--models") {
        models = args[i + 1];
      } else if (args[i] == "--seed") {
        config.seed = hairl::integer_argument(args[i], args[i + 1]);
      } else if (args[i] == "--steps") {
        config.total_steps = hairl::integer_argument(args[i], args[i + 1], 1);
      } else if (args[i] == "--threads") {
        config.threads = hairl::ThreadCount::parse(args[i + 1], args[i]);
      } else {
        std::fprintf(stderr, "unknown option %s\n", args[i].c_str());
        return usage();
      }
    }
    std::printf(
        "train_expert: %s, seed %llu, %llu env steps -> %s\n",
        config.task.c_str(), static_cast<unsigned long long>(config.seed),
        static_cast<unsigned long long>(config.total_steps), args[1].c_str());
    const hairl::ExpertResult result = hairl::train_expert(
        config, models, args[1], [](const hairl::ExpertProgress& p) {
          std::printf("iter %4d/%d  steps %9llu  %6.0f steps/s  train %8.1f",
                      p.iteration, p.iterations,
                      static_cast<unsigned long long>(p.env_steps),
                      p.steps_per_second, p.train_return);
          if (p.evaluated) {
            std::printf("  eval %8.1f +- %6.1f (best %8.1f)", p.eval_return,
                        p.eval_std, p.best_return);
          }
          std::printf("  kl %.4f  ev %.2f\n", p.ppo.approx_kl,
                      p.ppo.explained_variance);
          std::fflush(stdout);
        });
    std::printf(
        "train_expert done: %llu env steps in %.0f s (%.0f steps/s); %s "
        "scores %.1f +- %.1f (min %.1f, max %.1f) over %zu fresh episodes\n",
        static_cast<unsigned long long>(result.env_steps), result.seconds,
        result.env_steps / result.seconds, result.checkpoint.c_str(),
        result.final_eval.mean(), result.final_eval.std(),
        result.final_eval.min(), result.final_eval.max(),
        result.final_eval.returns.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train_expert: %s\n", e.what());
    return 1;
  }
  return 0;
}
