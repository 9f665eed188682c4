#include "hairl/rl/expert_training.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "hairl/core/random.h"
#include "hairl/core/stopwatch.h"
#include "hairl/core/text.h"
#include "hairl/io/checked_file.h"
#include "hairl/io/checkpoint.h"
#include "hairl/io/run_record.h"
#include "hairl/nn/threads.h"
#include "hairl/rl/collector.h"
#include "hairl/rl/ppo_run.h"
#include "hairl/rl/reward_scaler.h"
#include "hairl/sim/task.h"

namespace hairl {

namespace {
constexpr const char* kStateKind = "expert";

// metrics.csv's columns, defined once: X(column, its value for progress p).
#define HAIRL_EXPERT_RECORD(X)                      \
  X(iteration, double(p.iteration))                 \
  X(env_steps, double(p.env_steps))                 \
  X(seconds, p.seconds)                             \
  X(steps_per_second, p.steps_per_second)           \
  X(train_return, p.train_return)                   \
  X(eval_return, p.evaluated ? p.eval_return : NAN) \
  X(eval_std, p.evaluated ? p.eval_std : NAN)       \
  X(loss_low, p.ppo.loss_low)                       \
  X(loss_value, p.ppo.loss_value)                   \
  X(entropy_low, p.ppo.entropy_low)                 \
  X(approx_kl, p.ppo.approx_kl)                     \
  X(clip_fraction, p.ppo.clip_fraction)             \
  X(explained_variance, p.ppo.explained_variance)

std::vector<std::string> expert_columns() {
#define HAIRL_COLUMN(name, value) #name,
  return {HAIRL_EXPERT_RECORD(HAIRL_COLUMN)};
#undef HAIRL_COLUMN
}

std::vector<double> expert_row(const ExpertProgress& p) {
#define HAIRL_VALUE(name, value) value,
  return {HAIRL_EXPERT_RECORD(HAIRL_VALUE)};
#undef HAIRL_VALUE
}
#undef HAIRL_EXPERT_RECORD

// result.yaml: the run and its best checkpoint on fresh episodes.
std::string result_yaml(const ExpertConfig& config,
                        const ExpertResult& result) {
  std::ostringstream out;
  out.precision(10);
  out << "task: " << config.task << "\nseed: " << config.seed
      << "\nenv_steps: " << result.env_steps << "\nseconds: " << result.seconds
      << "\nsteps_per_second: " << result.env_steps / result.seconds
      << "\ncheckpoint: " << result.checkpoint
      << "\neval_episodes: " << result.final_eval.returns.size()
      << "\neval_mean: " << result.final_eval.mean()
      << "\neval_std: " << result.final_eval.std()
      << "\neval_min: " << result.final_eval.min()
      << "\neval_max: " << result.final_eval.max() << "\n";
  return out.str();
}
constexpr uint32_t kStateVersion = 2;

// What a stopped run needs to go on bit for bit (written after every
// evaluation, atomically): counters, LibTorch's generator (the minibatches
// draw from it) and the PPO run (the rollout slices' streams with it).
struct ExpertState {
  int iteration = 0;
  uint64_t env_steps = 0;
  double seconds = 0, best_return = -INFINITY;
};

// Everything that decides the run, as YAML: the configuration but for its
// thread count, which changes no result.
std::string run_identity(ExpertConfig config) {
  config.threads = ThreadCount();
  return config_to_yaml(config) + "policy:\n" + config_to_yaml(config.policy) +
         "ppo:\n" + config_to_yaml(config.ppo);
}

// The first line in which two identities differ, for the message.
std::string first_difference(const std::string& stored,
                             const std::string& wanted) {
  std::istringstream a(stored), b(wanted);
  std::string line_a, line_b;
  while (std::getline(a, line_a)) {
    if (!std::getline(b, line_b)) return "'" + line_a + "' against nothing";
    if (line_a != line_b) return "'" + line_a + "', not '" + line_b + "'";
  }
  return std::getline(b, line_b) ? "nothing against '" + line_b + "'"
                                 : "nothing";
}

void save_state(const std::string& path, const ExpertConfig& config,
                const ExpertState& state, const PpoRun& run) {
  torch::serialize::OutputArchive archive;
  archive.write("run", c10::IValue(run_identity(config)));
  archive.write("counters",
                torch::tensor({static_cast<int64_t>(state.iteration),
                               static_cast<int64_t>(state.env_steps)}));
  double figures[] = {state.seconds, state.best_return};
  archive.write("figures",
                torch::from_blob(figures, {2}, torch::kDouble).clone());
  archive.write("torch_rng", at::detail::getDefaultCPUGenerator().get_state());
  run.save(archive);
  std::ostringstream payload;
  archive.save_to(payload);
  write_checked_file(path, kStateKind, kStateVersion, payload.str());
}

ExpertState load_state(const std::string& path, const ExpertConfig& config,
                       PpoRun& run) {
  const std::string payload =
      read_checked_file(path, kStateKind, kStateVersion);
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(payload.data(), payload.size());
    c10::IValue identity;
    archive.read("run", identity);
    if (identity.toStringRef() != run_identity(config)) {
      throw std::invalid_argument(
          "it holds a run of another configuration (" +
          first_difference(identity.toStringRef(), run_identity(config)) +
          "); use another output folder or the run's own configuration");
    }
    torch::Tensor counters, figures, rng;
    archive.read("counters", counters);
    archive.read("figures", figures);
    archive.read("torch_rng", rng);
    run.load(archive);
    at::Generator generator = at::detail::getDefaultCPUGenerator();
    generator.set_state(rng);
    ExpertState state;
    state.iteration = static_cast<int>(counters[0].item<int64_t>());
    state.env_steps = static_cast<uint64_t>(counters[1].item<int64_t>());
    state.seconds = figures[0].item<double>();
    state.best_return = figures[1].item<double>();
    return state;
  } catch (const std::exception& e) {
    throw CheckpointError("expert training state '" + path +
                          "' cannot be resumed: " + first_line(e.what()));
  }
}
}  // namespace

void ExpertConfig::validate() const {
  if (total_steps == 0 || eval_every < 1 || eval_episodes < 1 ||
      threads.count < 0) {
    throw std::invalid_argument(
        "expert config: total_steps, eval_every and eval_episodes must be "
        "positive, threads auto or positive");
  }
  if (policy.kind != PolicyKind::kFlat) {
    throw std::invalid_argument("expert config: policy.kind is '" +
                                std::string(enum_name(policy.kind)) +
                                "'; train_expert trains flat policies");
  }
  make_task(task);  // throws for an unknown task
}

ExpertConfig read_expert_config(const Config& config) {
  ExpertConfig expert;
  std::vector<std::string> known = {"policy", "ppo"};
  detail::KeyCollector keys;
  expert.visit(keys);
  known.insert(known.end(), keys.keys.begin(), keys.keys.end());
  config.check_keys(known);
  detail::ConfigReader reader{config};
  expert.visit(reader);
  read_config(config.section("policy"), expert.policy);
  read_config(config.section("ppo"), expert.ppo);
  expert.validate();
  return expert;
}

ExpertResult train_expert(
    const ExpertConfig& config, const std::string& model_dir,
    const std::string& output_dir,
    const std::function<void(const ExpertProgress&)>& progress) {
  config.validate();
  const int threads = config.threads.resolve();
  set_compute_threads(1);  // updates on one thread: see nn/threads.h
  torch::manual_seed(config.seed);
  std::filesystem::create_directories(output_dir);

  const PpoConfig& ppo_config = config.ppo;
  PpoRun run(config.task, model_dir, config.seed, threads, config.policy,
             ppo_config);
  const std::string state_path = output_dir + "/state.pt";
  ExpertState state;
  if (std::filesystem::exists(state_path)) {
    state = load_state(state_path, config, run);
  }
  const std::string best_path = output_dir + "/expert.pt";
  PeriodicEvaluation evaluation(run, config.seed, config.eval_every,
                                config.eval_episodes, best_path);
  evaluation.restore_best_return(state.best_return);
  RunRecord record(output_dir + "/metrics.csv", output_dir + "/curve.png",
                   output_dir + "/result.yaml", expert_columns(),
                   state.iteration);
  const std::string title =
      "expert on " + config.task + ", seed " + std::to_string(config.seed);

  const uint64_t per_iteration =
      static_cast<uint64_t>(ppo_config.envs) * ppo_config.steps;
  const int iterations = static_cast<int>(
      (config.total_steps + per_iteration - 1) / per_iteration);
  // A resumed run's clock goes on from the seconds it had spent.
  const auto start =
      Clock::now() - std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(state.seconds));
  ExpertProgress p;
  p.iterations = iterations;
  p.best_return = state.best_return;
  p.iteration = state.iteration;
  p.env_steps = state.env_steps;
  p.seconds = state.seconds;
  for (int it = state.iteration; it < iterations; ++it) {
    const Rollout rollout = run.collector->collect(
        *run.policy, ppo_config.steps, ppo_config.normalize_observations,
        ppo_config.clip_actions);
    const torch::Tensor rewards =
        ppo_config.normalize_rewards
            ? run.scaler->scale(
                  rollout.env_rewards,
                  rollout.terminated.logical_or(rollout.truncated),
                  rollout.steps)
            : rollout.env_rewards;
    p.ppo =
        run.ppo->update(rollout, rewards, static_cast<double>(it) / iterations);

    p.iteration = it + 1;
    p.env_steps = p.iteration * per_iteration;
    p.seconds = seconds_since(start);
    p.steps_per_second = p.env_steps / p.seconds;
    // NaN when no episode ended this iteration (not the last one's figure).
    p.train_return = rollout.episode_returns.empty()
                         ? NAN
                         : std::accumulate(rollout.episode_returns.begin(),
                                           rollout.episode_returns.end(), 0.0) /
                               rollout.episode_returns.size();
    p.evaluated = evaluation.due(p.iteration, p.iteration == iterations);
    if (p.evaluated) {
      const EpisodeStats eval = evaluation.evaluate(p.env_steps);
      p.eval_return = eval.mean();
      p.eval_std = eval.std();
      p.best_return = evaluation.best_return();
    }
    record.row(expert_row(p));
    if (p.evaluated) {
      state.iteration = p.iteration;
      state.env_steps = p.env_steps;
      state.seconds = p.seconds;
      state.best_return = p.best_return;
      save_state(state_path, config, state, run);
      record.plot(title, NAN);
    }
    if (progress) progress(p);
  }
  save_policy(output_dir + "/last.pt", config.task, *run.policy, p.env_steps);

  ExpertResult result;
  result.checkpoint = best_path;
  result.env_steps = p.env_steps;
  result.seconds = p.seconds;
  PolicyCheckpoint best = load_policy(best_path);
  result.final_eval = evaluate_policy(
      *best.policy, run.model, run.task, config.eval_episodes,
      derive_seed(config.seed, seed_stream::kReport), ActMode::kDeterministic);
  record.write_result(result_yaml(config, result));
  return result;
}

}  // namespace hairl
