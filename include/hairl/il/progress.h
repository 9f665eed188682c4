// A training run's per-iteration record, defined once. HAIRL_PROGRESS_RECORD
// lists every column: X(name, ROS type, TrainerProgress member, in
// metrics.csv, "what it is"), in metrics.csv's column order. metrics.csv's
// header and rows (progress_columns, progress_row), TrainProgress.msg
// (generated from this list by scripts/train_progress_msg.py; a test checks
// that it is) and trainer_node's ~progress all come from it.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "hairl/rl/ppo.h"

// clang-format off
#define HAIRL_PROGRESS_RECORD(X) \
  X(iteration, int32, iteration, true, "") \
  X(iterations, int32, iterations, false, "the run's budget") \
  X(env_steps, uint64, env_steps, true, "") \
  X(seconds, float64, seconds, true, "training time, summed over the run's resumes") \
  X(steps_per_second, float64, steps_per_second, true, "") \
  X(train_return, float64, train_return, true, "mean return of the rollout's finished episodes (NaN: none)") \
  X(evaluated, bool, evaluated, false, "eval_* hold a fresh deterministic evaluation") \
  X(eval_return, float64, eval_return, true, "") \
  X(eval_std, float64, eval_std, true, "") \
  X(best_return, float64, best_return, false, "best evaluation so far (best.pt)") \
  X(demo_return, float64, demo_return, true, "the training demos' mean return (NaN: no rewards in the bags)") \
  X(expert_accuracy, float64, expert_accuracy, true, "discriminator, on the update's samples after it (NaN when it did not train)") \
  X(policy_accuracy, float64, policy_accuracy, true, "") \
  X(f_accuracy, float64, f_accuracy, true, "f alone at its best threshold") \
  X(discriminator_loss, float64, discriminator_loss, true, "") \
  X(posterior_loss, float64, posterior_loss, true, "") \
  X(bc_loss, float64, bc_loss, true, "") \
  X(imitation_reward, float64, imitation_reward, true, "mean learned reward of the rollout (terminal steps include the absorbing state's value)") \
  X(absorbing_reward, float64, absorbing_reward, true, "the learned reward per step after a termination (NaN without absorbing)") \
  X(loss_high, float64, ppo.loss_high, true, "PPO's losses and entropies, means over its minibatches") \
  X(loss_low, float64, ppo.loss_low, true, "") \
  X(loss_value, float64, ppo.loss_value, true, "") \
  X(entropy_high, float64, ppo.entropy_high, true, "") \
  X(entropy_low, float64, ppo.entropy_low, true, "") \
  X(approx_kl, float64, ppo.approx_kl, true, "") \
  X(time_rollout, float64, time_rollout, true, "seconds of this iteration by phase") \
  X(time_e_step, float64, time_e_step, true, "") \
  X(time_discriminator, float64, time_discriminator, true, "") \
  X(time_posterior, float64, time_posterior, true, "") \
  X(time_ppo, float64, time_ppo, true, "") \
  X(time_evaluation, float64, time_evaluation, true, "") \
  X(eval_success_rate, float64, eval_success_rate, true, "evaluated episodes that reached the goal (tasks with one: AntPush)") \
  X(option_agreement, float64, option_agreement, true, "the E-step's demo labels against the demos' own (demo_labels check), best many-to-one mapping")
// clang-format on

namespace hairl {

struct TrainerProgress {
  int iteration = 0, iterations = 0;
  uint64_t env_steps = 0;
  double seconds = 0, steps_per_second = 0;
  double train_return = NAN;  // episodes finished in this iteration's rollout
  bool evaluated = false;
  double eval_return = NAN, eval_std = NAN, best_return = NAN;
  // Evaluated episodes that reached the goal (tasks with one: AntPush).
  double eval_success_rate = NAN;
  // The E-step's demo labels against the demos' own (demo_labels "check"),
  // under the best many-to-one mapping of options to true labels.
  double option_agreement = NAN;
  double demo_return = NAN;  // the training demos' mean episode return
  // The discriminator's accuracy on the update's samples after it, and its
  // last epoch's loss (NaN in iterations it did not train, and the loss when
  // discriminator_max_accuracy stopped it before its first epoch).
  double expert_accuracy = NAN, policy_accuracy = NAN;
  // f alone at its best threshold (see best_threshold_accuracy).
  double f_accuracy = NAN;
  double discriminator_loss = NAN, posterior_loss = NAN, bc_loss = NAN;
  double imitation_reward = NAN;  // mean learned reward of the rollout
  double absorbing_reward = NAN;  // per step after a termination (absorbing)
  PpoStats ppo;
  // Where the iteration's time went, seconds.
  double time_rollout = 0, time_e_step = 0, time_discriminator = 0,
         time_posterior = 0, time_ppo = 0, time_evaluation = 0;
};

// metrics.csv's header, and one iteration's row.
std::vector<std::string> progress_columns();
std::vector<double> progress_row(const TrainerProgress& progress);

// The console's line for one iteration (no newline): hairl_train prints it,
// trainer_node logs it.
std::string progress_line(const TrainerProgress& progress);

}  // namespace hairl
