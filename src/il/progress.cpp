#include "hairl/il/progress.h"

#include <algorithm>
#include <cstdio>

namespace hairl {

std::vector<std::string> progress_columns() {
  std::vector<std::string> columns;
#define HAIRL_COLUMN_NAME(name, type, member, csv, doc) \
  if (csv) columns.push_back(#name);
  HAIRL_PROGRESS_RECORD(HAIRL_COLUMN_NAME)
#undef HAIRL_COLUMN_NAME
  return columns;
}

std::vector<double> progress_row(const TrainerProgress& p) {
  std::vector<double> row;
#define HAIRL_COLUMN_VALUE(name, type, member, csv, doc) \
  if (csv) row.push_back(static_cast<double>(p.member));
  HAIRL_PROGRESS_RECORD(HAIRL_COLUMN_VALUE)
#undef HAIRL_COLUMN_VALUE
  return row;
}

std::string progress_line(const TrainerProgress& p) {
  std::string line;
  char part[160];
  const auto add = [&](int n) { line.append(part, std::max(0, n)); };
  add(std::snprintf(part, sizeof(part),
                    "iter %4d/%d  steps %9llu  %5.0f steps/s  train %7.1f",
                    p.iteration, p.iterations,
                    static_cast<unsigned long long>(p.env_steps),
                    p.steps_per_second, p.train_return));
  if (p.evaluated) {
    add(std::snprintf(part, sizeof(part), "  eval %7.1f +- %6.1f",
                      p.eval_return, p.eval_std));
  }
  if (std::isfinite(p.expert_accuracy)) {
    add(std::snprintf(part, sizeof(part), "  D acc %.2f/%.2f f %.2f",
                      p.expert_accuracy, p.policy_accuracy, p.f_accuracy));
  }
  if (std::isfinite(p.bc_loss)) {
    add(std::snprintf(part, sizeof(part), "  bc loss %.3f", p.bc_loss));
  }
  add(std::snprintf(
      part, sizeof(part),
      "  [roll %.2f e %.2f D %.2f post %.2f ppo %.2f eval %.2f s]",
      p.time_rollout, p.time_e_step, p.time_discriminator, p.time_posterior,
      p.time_ppo, p.time_evaluation));
  return line;
}

}  // namespace hairl
