// hairl_train: learns a policy from demonstration bags (H-AIRL or any
// variant of config/hairl.yaml's `algo`), without ROS running.
//
//   hairl_train CONFIG.yaml OUTPUT_DIR --demos BAG [BAG...] [--algo A]
//               [--task T] [--seed N] [--iterations N] [--demo-steps N]
//               [--threads N|auto] [--models DIR]
//   hairl_train CONFIG.yaml OUTPUT_DIR --algo ppo|option_ppo
//               --reward REWARD.pt [...]
//   hairl_train --resume OUTPUT_DIR [--iterations N] [--models DIR]
//
// --iterations on --resume changes the run's budget (a finished run goes
// on); the learning-rate schedule then stretches to the new end.
//
// One line per iteration; SIGINT/SIGTERM stop after a checkpoint. At the end
// the final policy is evaluated and OUTPUT_DIR/result.yaml written.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "arguments.h"
#include "hairl/il/run_start.h"
#include "hairl/il/run_summary.h"

namespace {
std::atomic<bool> stop_requested{false};
void on_signal(int) { stop_requested = true; }

constexpr char kUsage[] =
    "usage: hairl_train CONFIG.yaml OUTPUT_DIR --demos BAG [BAG...] "
    "[--algo A] [--task T] [--seed N] [--iterations N] "
    "[--demo-steps N] [--threads N|auto] [--models DIR]\n"
    "       hairl_train CONFIG.yaml OUTPUT_DIR --algo "
    "ppo|option_ppo --reward REWARD.pt [...]\n"
    "       hairl_train --resume OUTPUT_DIR [--iterations N] "
    "[--models DIR]\n";
int usage() { return hairl::refuse_with_usage(kUsage); }

void print(const hairl::TrainerProgress& p) {
  std::printf("%s\n", hairl::progress_line(p).c_str());
  std::fflush(stdout);
}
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
  hairl::RunRequest request;
  request.models = HAIRL_MODEL_DIR;
  try {
    if (args.size() >= 2 && args[0] == "--resume") {
      std::string iterations;
      if (args.size() % 2 != 0) return usage();
      for (size_t i = 2; i + 1 < args.size(); i += 2) {
        if (args[i] == "--models") {
          request.models = args[i + 1];
        } else if (args[i] == "--iterations") {
          iterations = args[i + 1];
        } else {
          return usage();
        }
      }
      request.resume = true;
      request.output = args[1];
      if (!iterations.empty()) {
        request.iterations = static_cast<int>(
            hairl::integer_argument("--iterations", iterations, 1));
      }
    } else {
      if (args.size() < 2) return usage();
      request.config_file = args[0];
      request.output = args[1];
      for (size_t i = 2; i < args.size();) {
        const std::string& flag = args[i];
        if (flag == "--demos") {
          for (++i; i < args.size() && args[i].rfind("--", 0) != 0; ++i) {
            request.demos.push_back(args[i]);
          }
          continue;
        }
        if (i + 1 >= args.size()) return usage();
        const std::string& value = args[i + 1];
        if (flag == "--algo") {
          request.algo = value;
        } else if (flag == "--reward") {
          request.reward = value;
        } else if (flag == "--task") {
          request.task = value;
        } else if (flag == "--seed") {
          request.seed = hairl::integer_argument("--seed", value);
        } else if (flag == "--iterations") {
          request.iterations =
              static_cast<int>(hairl::integer_argument(flag, value, 1));
        } else if (flag == "--demo-steps") {
          request.demo_steps = hairl::integer_argument(flag, value);
        } else if (flag == "--threads") {
          request.threads = hairl::ThreadCount::parse(value, flag);
        } else if (flag == "--models") {
          request.models = value;
        } else {
          std::fprintf(stderr, "unknown option %s\n", flag.c_str());
          return usage();
        }
        i += 2;
      }
    }
    hairl::StartedRun run = hairl::start_run(request);
    for (const std::string& w : run.warnings) {
      std::fprintf(stderr, "hairl_train: %s\n", w.c_str());
    }
    std::printf("hairl_train: %s\n", run.description.c_str());
    hairl::Trainer* trainer = run.trainer.get();
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    hairl::run_training(*trainer, stop_requested, print);
    if (!trainer->done()) {
      std::printf(
          "hairl_train: stopped at iteration %d; resume with "
          "hairl_train --resume %s\n",
          trainer->iteration(), trainer->files().folder.c_str());
      return 0;
    }
    const hairl::Trainer::Report report =
        trainer->report(trainer->config().final_episodes);
    std::printf("hairl_train: %s\n",
                hairl::run_summary(*trainer, report).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hairl_train: %s\n", e.what());
    return 1;
  }
  return 0;
}
