#include "hairl/il/run_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "hairl/sim/task.h"

namespace hairl {

std::string run_summary(const Trainer& trainer, const Trainer::Report& report) {
  const TrainerConfig& c = trainer.config();
  const RunFiles& f = trainer.files();
  const EpisodeStats& stats = report.deterministic;
  char line[512];
  const auto row = [&line](const std::string& name, const EpisodeStats& s) {
    const double mean_length =
        std::accumulate(s.lengths.begin(), s.lengths.end(), 0.0) /
        std::max<size_t>(1, s.lengths.size());
    std::snprintf(line, sizeof(line),
                  "  %-28s %10.1f %9.1f %9.1f %9.1f %8.0f\n", name.c_str(),
                  s.mean(), s.std(), s.min(), s.max(), mean_length);
    return std::string(line);
  };
  std::string text = c.algo + " on " + c.task + " (seed " +
                     std::to_string(c.seed) + ") finished " +
                     std::to_string(trainer.iteration()) + " iterations\n";
  std::snprintf(
      line, sizeof(line), "  %-28s %10s %9s %9s %9s %8s\n",
      ("final policy, " + std::to_string(stats.returns.size()) + " episodes")
          .c_str(),
      "mean", "std", "min", "max", "length");
  text += line;
  text += row("deterministic (the result)", stats);
  // Beside the result, not in place of it (see ActMode).
  if (!report.sampled_options.returns.empty()) {
    text += row("options sampled, mean action", report.sampled_options);
  }
  if (make_task(c.task)->has_goal()) {
    std::snprintf(line, sizeof(line), "  %-28s %9.1f %%\n",
                  "success rate (deterministic)", 100.0 * stats.success_rate());
    text += line;
  }
  if (std::isfinite(trainer.demo_return())) {
    std::snprintf(line, sizeof(line),
                  "  %-28s %10.1f   (final / demos: %.1f %%)\n",
                  "demonstrations", trainer.demo_return(),
                  100.0 * stats.mean() / trainer.demo_return());
    text += line;
  }
  std::snprintf(line, sizeof(line), "  %-28s %10.1f\n",
                "best periodic evaluation", trainer.best_return());
  text += line;
  text += "  checkpoint " + f.policy + " (best: " + f.best + ")\n";
  text += "  metrics    " + f.metrics + "\n";
  text += "  curve      " + f.curve + "\n";
  text += "  result     " + f.result;
  return text;
}

}  // namespace hairl
