// Simulation benchmark: raw mj_step against hairl's Env and EnvBatch on the
// same physics work, reported as ratios measured in one run.
//
//   hairl_bench MODEL_DIR [--task hopper] [--steps 20000] [--raw-rate-file F]
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "arguments.h"
#include "hairl/core/stopwatch.h"
#include "hairl/sim/env.h"
#include "hairl/sim/env_batch.h"

namespace {

constexpr char kUsage[] =
    "usage: hairl_bench MODEL_DIR [--task NAME] [--steps N] "
    "[--raw-rate-file FILE]\n";

using hairl::Clock;
using hairl::seconds_since;

// One recorded rollout: the state after each reset and every action, so that
// raw MuJoCo can replay exactly the physics the Env did.
struct Recording {
  std::vector<std::vector<double>> start_qpos, start_qvel;
  std::vector<std::vector<Eigen::VectorXd>> actions;
};

double time_env(hairl::Env& env, int steps, hairl::Rng& rng, Recording* rec) {
  std::vector<Eigen::VectorXd> actions(steps);
  for (auto& a : actions) {
    a.resize(env.action_size());
    for (int i = 0; i < a.size(); ++i) a[i] = rng.uniform(-1.0, 1.0);
  }
  const mjModel& m = env.model();
  auto record_start = [&] {
    if (!rec) return;
    rec->start_qpos.emplace_back(env.data().qpos, env.data().qpos + m.nq);
    rec->start_qvel.emplace_back(env.data().qvel, env.data().qvel + m.nv);
    rec->actions.emplace_back();
  };
  env.reset(1);
  record_start();
  const auto start = Clock::now();
  for (int k = 0; k < steps; ++k) {
    if (rec) rec->actions.back().push_back(actions[k]);
    if (env.step(actions[k]).done()) {
      env.reset();
      record_start();
    }
  }
  return seconds_since(start);
}

double time_raw(const mjModel* m, mjData* d, const Recording& rec,
                int frame_skip) {
  const auto start = Clock::now();
  for (size_t e = 0; e < rec.actions.size(); ++e) {
    mju_copy(d->qpos, rec.start_qpos[e].data(), m->nq);
    mju_copy(d->qvel, rec.start_qvel[e].data(), m->nv);
    mj_forward(m, d);
    for (const auto& a : rec.actions[e]) {
      mju_copy(d->ctrl, a.data(), m->nu);
      for (int k = 0; k < frame_skip; ++k) mj_step(m, d);
    }
  }
  return seconds_since(start);
}

}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) return hairl::show_usage(kUsage);
  if (argc < 2 || argc % 2 != 0) return hairl::refuse_with_usage(kUsage);
  std::string model_dir = argv[1], task_name = "hopper", rate_file;
  int steps = 20000;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--task") {
      task_name = argv[i + 1];
    } else if (flag == "--steps") {
      try {
        steps = static_cast<int>(hairl::integer_argument(flag, argv[i + 1], 1));
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "hairl_bench: %s\n", e.what());
        return 2;
      }
    } else if (flag == "--raw-rate-file") {
      rate_file = argv[i + 1];
    } else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  std::shared_ptr<const hairl::Task> task = hairl::make_task(task_name);
  hairl::ModelPtr model =
      hairl::load_model(model_dir + "/" + task->model_file());
  const int skip = task->frame_skip();
  hairl::Env env(model, task, 0);
  mjData* raw = mj_makeData(model.get());

  // Alternate the two measurements and keep the best of each, so that noise
  // from the other core hits both alike.
  double best_env = 1e300, best_raw = 1e300;
  for (int round = 0; round < 5; ++round) {
    hairl::Rng rng(42);
    Recording rec;
    best_env = std::min(best_env, time_env(env, steps, rng, &rec));
    best_raw = std::min(best_raw, time_raw(model.get(), raw, rec, skip));
  }
  mj_deleteData(raw);
  const double raw_mj_step_rate = steps * skip / best_raw;
  const double raw_env_rate = steps / best_raw;  // 4 raw mj_step per env step
  const double env_rate = steps / best_env;

  std::printf("%s benchmark (%d env steps per measurement, best of 5)\n",
              task_name.c_str(), steps);
  std::printf("%-34s %14s %22s\n", "what", "rate (/s)", "cost vs raw MuJoCo");
  std::printf("%-34s %14.0f %22s\n", "raw mj_step", raw_mj_step_rate,
              "1 mj_step");
  std::printf("%-34s %14.0f %17.3f x %d\n", "env step (frame skip)", env_rate,
              raw_env_rate / env_rate, skip);

  // Batches: timed against a raw replay of exactly the physics they did.
  // With two threads the batch steps in two slices at once: its cost per
  // env step falls below the one-thread replay's.
  for (auto [count, threads] :
       {std::pair{1, 1}, std::pair{8, 1}, std::pair{8, 2}, std::pair{64, 1},
        std::pair{64, 2}}) {
    hairl::EnvBatch batch(model, task, count, 0, threads);
    hairl::RowMatrix actions(count, batch.action_size());
    const int batch_steps = std::max(1, steps / count);
    const mjModel& m = *model;
    double best = 1e300, best_replay = 1e300;
    for (int round = 0; round < 3; ++round) {
      hairl::Rng rng(7);
      std::vector<Recording> recs(count);
      auto record_start = [&](int i) {
        const mjData& d = batch.env(i).data();
        recs[i].start_qpos.emplace_back(d.qpos, d.qpos + m.nq);
        recs[i].start_qvel.emplace_back(d.qvel, d.qvel + m.nv);
        recs[i].actions.emplace_back();
      };
      batch.reset();
      for (int i = 0; i < count; ++i) record_start(i);
      std::vector<hairl::RowMatrix> all_actions(batch_steps, actions);
      for (auto& a : all_actions) {
        for (int i = 0; i < a.size(); ++i) a.data()[i] = rng.uniform(-1.0, 1.0);
      }
      const auto start = Clock::now();
      for (const auto& a : all_actions) batch.step(a);
      best = std::min(best, seconds_since(start));
      // Re-run untimed to record what each environment did.
      batch.reset();
      for (const auto& a : all_actions) {
        const hairl::BatchStep& step = batch.step(a);
        for (int i = 0; i < count; ++i) {
          recs[i].actions.back().push_back(a.row(i).transpose());
          if (step.terminated[i] || step.truncated[i]) record_start(i);
        }
      }
      mjData* replay = mj_makeData(model.get());
      const auto replay_start = Clock::now();
      for (const auto& rec : recs) time_raw(model.get(), replay, rec, skip);
      best_replay = std::min(best_replay, seconds_since(replay_start));
      mj_deleteData(replay);
    }
    const double rate = batch_steps * count / best;
    char label[64];
    std::snprintf(label, sizeof(label), "batch of %d envs, %d thread%s", count,
                  threads, threads == 1 ? "" : "s");
    std::printf("%-34s %14.0f %17.3f x %d\n", label, rate, best / best_replay,
                skip);
  }
  if (!rate_file.empty()) {
    if (FILE* f = std::fopen(rate_file.c_str(), "w")) {
      std::fprintf(f, "%.3f\n", raw_env_rate);
      std::fclose(f);
    }
  }
  return 0;
}
