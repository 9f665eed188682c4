// hairl_bench_options: do the learned options mean something? Records
// demos of the patrol task's scripted expert (two sub-behaviours, invisible
// in the observation), strips their labels, trains CONFIG on them, and
// prints the agreement of the trained policy's Viterbi labels with the true
// sub-behaviours (best renaming), as the benchmark asks (>= 90 %).
//
//   hairl_bench_options CONFIG.yaml OUTPUT_DIR [--seed N] [--iterations N]
//                       [--episodes N]
#include <cstdio>
#include <string>

#include "arguments.h"
#include "hairl/il/label_agreement.h"
#include "hairl/il/trainer.h"
#include "hairl/sim/env.h"

namespace {
constexpr char kUsage[] =
    "usage: hairl_bench_options CONFIG.yaml OUTPUT_DIR [--seed N] "
    "[--iterations N] [--episodes N]\n";
}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) return hairl::show_usage(kUsage);
  if (argc < 3 || argc % 2 == 0) return hairl::refuse_with_usage(kUsage);
  try {
    hairl::TrainerConfig config =
        hairl::read_trainer_config(hairl::Config::from_file(argv[1]));
    int episodes = 8;
    for (int i = 3; i + 1 < argc; i += 2) {
      const std::string flag = argv[i];
      if (flag == "--seed") {
        config.seed = hairl::integer_argument(argv[i], argv[i + 1]);
      } else if (flag == "--iterations") {
        config.iterations = hairl::integer_argument(argv[i], argv[i + 1], 1);
      } else if (flag == "--episodes") {
        episodes = hairl::integer_argument(argv[i], argv[i + 1], 1);
      } else {
        std::fprintf(stderr, "unknown option %s\n", flag.c_str());
        return 2;
      }
    }
    config.task = "patrol";
    config.demo_steps = 0;
    std::shared_ptr<const hairl::Task> task = hairl::make_task("patrol");
    hairl::ModelPtr model = hairl::load_model(std::string(HAIRL_MODEL_DIR) +
                                              "/" + task->model_file());
    hairl::Env env(model, task, hairl::derive_seed(config.seed, 77));
    hairl::Demonstrations demos;
    demos.task = "patrol";
    demos.observation_size = env.observation_size();
    demos.action_size = env.action_size();
    std::vector<int64_t> truth;
    for (int e = 0; e < episodes; ++e) {
      env.reset();
      int option = env.observation()[0] < 0 ? 1 : 0;
      hairl::DemoEpisode episode;
      episode.observations.resize(task->horizon(), demos.observation_size);
      episode.actions.resize(task->horizon(), demos.action_size);
      episode.rewards.resize(task->horizon());
      for (int t = 0; t < task->horizon(); ++t) {
        Eigen::VectorXd action(1);
        option = hairl::patrol_expert_action(env.observation().data(), option,
                                             action.data());
        episode.observations.row(t) = env.observation();
        episode.actions.row(t) = action;
        truth.push_back(option);
        episode.rewards[t] = env.step(action).reward;
      }
      demos.episodes.push_back(std::move(episode));
    }
    hairl::Trainer trainer(config, demos, HAIRL_MODEL_DIR, argv[2]);
    std::atomic<bool> stop{false};
    hairl::run_training(trainer, stop, nullptr);
    std::vector<int64_t> found;
    for (const auto& labels : trainer.infer_options(demos)) {
      found.insert(found.end(), labels.begin(), labels.end());
    }
    std::printf(
        "hairl_bench_options: %s, seed %llu, %d iterations, %d options, warm "
        "start %d epochs: label agreement %.3f (target >= 0.9)\n",
        config.algo.c_str(), static_cast<unsigned long long>(config.seed),
        config.iterations, trainer.policy()->num_options(),
        config.bc_pretrain_epochs,
        hairl::label_agreement(found, truth, trainer.policy()->num_options()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hairl_bench_options: %s\n", e.what());
    return 1;
  }
  return 0;
}
