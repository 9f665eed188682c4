// What a rollout worker's job moves (rl/slice_job.h): for each task, one
// slice of config/hairl.yaml's ppo.slice_envs environments and ppo.steps
// steps, the bytes out (the slice's state, the policy) and back (the
// rollout, the new state), and the time to make the job, run it in a
// SliceWorker, and take its result back.
//
//   hairl_bench_workers CONFIG.yaml MODELS_DIR [TASK...]
#include <torch/torch.h>

#include <cstdio>
#include <string>
#include <vector>

#include "arguments.h"
#include "hairl/core/config.h"
#include "hairl/core/stopwatch.h"
#include "hairl/il/trainer_config.h"
#include "hairl/io/checkpoint.h"
#include "hairl/nn/threads.h"
#include "hairl/rl/slice_job.h"
#include "hairl/sim/task.h"

namespace {

constexpr char kUsage[] =
    "usage: hairl_bench_workers CONFIG.yaml MODELS_DIR [TASK...]\n";
using hairl::Clock;
using hairl::seconds_since;
}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) return hairl::show_usage(kUsage);
  if (argc < 3) return hairl::refuse_with_usage(kUsage);
  std::vector<std::string> tasks(argv + 3, argv + argc);
  if (tasks.empty()) tasks = {"hopper", "antpush"};
  hairl::set_compute_threads(1);
  std::printf("%-8s %12s %12s %12s %10s %10s %10s\n", "task", "slice",
              "out (B)", "back (B)", "make (s)", "run (s)", "take (s)");
  for (const std::string& name : tasks) {
    const hairl::TrainerConfig config =
        hairl::read_trainer_config(hairl::Config::from_file(argv[1]), name);
    auto task = std::shared_ptr<const hairl::Task>(hairl::make_task(name));
    const hairl::ModelPtr model =
        hairl::load_model(std::string(argv[2]) + "/" + task->model_file());
    hairl::RolloutSlice slice(model, task, 0, config.ppo.slice_envs, 1);
    hairl::PolicyConfig policy_config = config.policy;
    policy_config.kind = hairl::PolicyKind::kOption;
    hairl::Policy policy = hairl::make_policy(
        slice.observation_size(), slice.action_size(), policy_config);
    policy->eval();
    hairl::SliceJob job;
    job.task = name;
    job.envs = slice.envs();
    job.steps = config.ppo.steps;
    auto start = Clock::now();
    job.slice_state = hairl::slice_state_bytes(slice);
    job.policy = hairl::policy_checkpoint_bytes(name, *policy, 0);
    const double make = seconds_since(start);
    hairl::SliceWorker worker(argv[2]);
    start = Clock::now();
    const hairl::SliceJobResult result = worker.run(job);
    const double run = seconds_since(start);
    start = Clock::now();
    hairl::decode_slice_rollout(result.rollout);
    hairl::load_slice_state(slice, result.slice_state);
    const double take = seconds_since(start);
    char shape[32];
    std::snprintf(shape, sizeof(shape), "%d x %d", job.envs, job.steps);
    std::printf("%-8s %12s %12zu %12zu %10.3f %10.3f %10.3f\n", name.c_str(),
                shape, job.slice_state.size() + job.policy.size(),
                result.rollout.size() + result.slice_state.size(), make, run,
                take);
  }
  return 0;
}
