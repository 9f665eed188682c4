#include "hairl/il/run_start.h"

#include <stdexcept>

#include "hairl/ros/demo_bag.h"

namespace hairl {

StartedRun start_run(const RunRequest& request) {
  StartedRun run;
  if (request.resume) {
    if (request.output.empty()) {
      throw std::invalid_argument("resume needs the run folder in output");
    }
    run.trainer = Trainer::resume(request.output, request.models);
    if (request.iterations) run.trainer->set_iterations(*request.iterations);
    run.description = "resuming " + run.trainer->files().folder +
                      " at iteration " +
                      std::to_string(run.trainer->iteration()) + " of " +
                      std::to_string(run.trainer->config().iterations);
    return run;
  }
  // The task picks its section of the config.
  TrainerConfig config =
      read_trainer_config(Config::from_file(request.config_file), request.task);
  if (!request.algo.empty()) config.algo = request.algo;
  if (request.seed) config.seed = *request.seed;
  if (request.iterations) config.iterations = *request.iterations;
  if (request.demo_steps) config.demo_steps = *request.demo_steps;
  if (request.threads) config.threads = *request.threads;
  if (!request.reward.empty()) config.reward = request.reward;
  config.validate();
  const bool learns_from_demos =
      algorithm(config.algo).imitation != Imitation::kNone;
  if (learns_from_demos && request.demos.empty()) {
    throw std::invalid_argument("no demonstration bags given");
  }
  if (!learns_from_demos && !request.demos.empty()) {
    throw std::invalid_argument(
        "algo " + config.algo + " trains on the learned reward '" +
        config.reward + "', not on demonstrations: give no demo bags");
  }
  const std::string output = !request.output.empty()
                                 ? request.output
                                 : request.output_root + "/" + config.task +
                                       "_" + config.algo + "_s" +
                                       std::to_string(config.seed);
  DemoLoadReport report;
  Demonstrations demos;
  if (learns_from_demos) {
    demos = load_demo_bags(request.demos, config.task, &report);
  }
  run.warnings = report.warnings;
  run.trainer =
      std::make_unique<Trainer>(config, demos, request.models, output);
  if (!learns_from_demos) {
    run.description = "training " + config.algo + " on " + config.task +
                      " (seed " + std::to_string(config.seed) + "), " +
                      std::to_string(config.iterations) +
                      " iterations, on the learned reward " + config.reward +
                      ", in " + run.trainer->files().folder;
    return run;
  }
  const size_t episodes = run.trainer->demo_episodes();
  run.description = "training " + config.algo + " on " + config.task +
                    " (seed " + std::to_string(config.seed) + "), " +
                    std::to_string(config.iterations) + " iterations, " +
                    std::to_string(episodes) + " demo episode" +
                    (episodes == 1 ? "" : "s") + " (" +
                    std::to_string(run.trainer->demo_steps()) + " steps), in " +
                    run.trainer->files().folder;
  return run;
}

}  // namespace hairl
