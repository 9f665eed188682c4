// Starting a training run, however it was asked for: hairl_train's flags,
// trainer_node's parameters and its ~train service all come here.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hairl/core/config.h"
#include "hairl/il/trainer.h"

namespace hairl {

// Unset or empty settings keep the config file's.
struct RunRequest {
  std::string config_file;  // YAML (a fresh run; a resumed one has its own)
  std::string task, algo;
  std::optional<uint64_t> seed;
  std::optional<int> iterations;  // on a resume: a new budget
  std::optional<int64_t> demo_steps;
  std::optional<ThreadCount> threads;
  std::vector<std::string> demos;  // bags (none for ppo and option_ppo)
  std::string reward;              // the learned reward of ppo and option_ppo
  // A fresh run's folder (empty: output_root/TASK_ALGO_sSEED), or, with
  // resume, the run to continue from its last checkpoint.
  std::string output, output_root;
  bool resume = false;
  std::string models;  // the MuJoCo model folder
};

struct StartedRun {
  std::unique_ptr<Trainer> trainer;
  std::vector<std::string> warnings;  // what loading the demos dropped
  // "training hairl on hopper (seed 0), 2000 iterations, 1 demo episode
  // (1000 steps), in DIR" or "resuming DIR at iteration 120 of 2000".
  std::string description;
};

// Reads the config (its task's section for the request's task), applies the
// request, validates, loads the demos and builds (or resumes) the trainer.
// Throws std::invalid_argument, DemoBagError or CheckpointError naming what
// is wrong.
StartedRun start_run(const RunRequest& request);

}  // namespace hairl
