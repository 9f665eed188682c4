// hairl_train: learns a policy from demonstration bags (H-AIRL or any
// variant of config/hairl.yaml's `algo`), without ROS running.
//
//   hairl_train CONFIG.yaml OUTPUT_DIR --demos BAG [BAG...] [--algo A]
//               [--task T] [--seed N] [--iterations N] [--demo-steps N]
//               [--threads N|auto] [--models DIR]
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
#include "hairl/il/run_summary.h"
#include "hairl/il/trainer.h"
#include "hairl/ros/demo_bag.h"

namespace {
std::atomic<bool> stop_requested{false};
void on_signal(int) { stop_requested = true; }

int usage() {
  std::fprintf(stderr,
               "usage: hairl_train CONFIG.yaml OUTPUT_DIR --demos BAG [BAG...] "
               "[--algo A] [--task T] [--seed N] [--iterations N] "
               "[--demo-steps N] [--threads N|auto] [--models DIR]\n"
               "       hairl_train --resume OUTPUT_DIR [--iterations N] "
               "[--models DIR]\n");
  return 2;
}

void print(const hairl::TrainerProgress& p) {
  std::printf("iter %4d/%d  steps %9llu  %5.0f steps/s  train %7.1f",
              p.iteration, p.iterations,
              static_cast<unsigned long long>(p.env_steps), p.steps_per_second,
              p.train_return);
  if (p.evaluated)
    std::printf("  eval %7.1f +- %6.1f", p.eval_return, p.eval_std);
  if (std::isfinite(p.expert_accuracy)) {
    std::printf("  D acc %.2f/%.2f f %.2f", p.expert_accuracy,
                p.policy_accuracy, p.f_accuracy);
  }
  if (std::isfinite(p.bc_loss)) std::printf("  bc loss %.3f", p.bc_loss);
  std::printf("  [roll %.2f e %.2f D %.2f post %.2f ppo %.2f eval %.2f s]\n",
              p.time_rollout, p.time_e_step, p.time_discriminator,
              p.time_posterior, p.time_ppo, p.time_evaluation);
  std::fflush(stdout);
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("__", 0) == 0) continue;  // roslaunch's __name:= and __log:=
    args.push_back(arg);
  }
  std::string models = HAIRL_MODEL_DIR;
  try {
    std::unique_ptr<hairl::Trainer> trainer;
    if (args.size() >= 2 && args[0] == "--resume") {
      std::string iterations;
      if (args.size() % 2 != 0) return usage();
      for (size_t i = 2; i + 1 < args.size(); i += 2) {
        if (args[i] == "--models") {
          models = args[i + 1];
        } else if (args[i] == "--iterations") {
          iterations = args[i + 1];
        } else {
          return usage();
        }
      }
      trainer = hairl::Trainer::resume(args[1], models);
      if (!iterations.empty()) {
        trainer->set_iterations(static_cast<int>(
            hairl::integer_argument("--iterations", iterations, 1)));
      }
      std::printf("hairl_train: resuming %s at iteration %d of %d\n",
                  args[1].c_str(), trainer->iteration(),
                  trainer->config().iterations);
    } else {
      if (args.size() < 2) return usage();
      // The task picks its section of the config, so flags are read first.
      std::vector<std::string> bags;
      std::string algo, task, seed, iterations, demo_steps, threads;
      for (size_t i = 2; i < args.size();) {
        const std::string& flag = args[i];
        if (flag == "--demos") {
          for (++i; i < args.size() && args[i].rfind("--", 0) != 0; ++i) {
            bags.push_back(args[i]);
          }
          continue;
        }
        if (i + 1 >= args.size()) return usage();
        const std::string& value = args[i + 1];
        if (flag == "--algo") {
          algo = value;
        } else if (flag == "--task") {
          task = value;
        } else if (flag == "--seed") {
          seed = value;
        } else if (flag == "--iterations") {
          iterations = value;
        } else if (flag == "--demo-steps") {
          demo_steps = value;
        } else if (flag == "--threads") {
          threads = value;
        } else if (flag == "--models") {
          models = value;
        } else {
          std::fprintf(stderr, "unknown option %s\n", flag.c_str());
          return usage();
        }
        i += 2;
      }
      hairl::TrainerConfig config =
          hairl::read_trainer_config(hairl::Config::from_file(args[0]), task);
      if (!algo.empty()) config.algo = algo;
      if (!seed.empty()) config.seed = hairl::integer_argument("--seed", seed);
      if (!iterations.empty()) {
        config.iterations =
            hairl::integer_argument("--iterations", iterations, 1);
      }
      if (!demo_steps.empty()) {
        config.demo_steps = hairl::integer_argument("--demo-steps", demo_steps);
      }
      if (!threads.empty()) {
        config.threads = hairl::ThreadCount::parse(threads, "--threads");
      }
      if (bags.empty()) return usage();
      config.validate();
      hairl::DemoLoadReport report;
      const hairl::Demonstrations demos =
          hairl::load_demo_bags(bags, config.task, &report);
      for (const auto& w : report.warnings) {
        std::fprintf(stderr, "hairl_train: %s\n", w.c_str());
      }
      trainer =
          std::make_unique<hairl::Trainer>(config, demos, models, args[1]);
      std::printf(
          "hairl_train: %s on %s, seed %llu, %d iterations, %zu demo episodes "
          "(%zu steps) -> %s\n",
          config.algo.c_str(), config.task.c_str(),
          static_cast<unsigned long long>(config.seed), config.iterations,
          trainer->demo_episodes(), static_cast<size_t>(trainer->demo_steps()),
          args[1].c_str());
    }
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
