// What a training run writes beside its checkpoints, the same for expert
// training and the imitation trainer: metrics.csv (one row per iteration,
// flushed), curve.png drawn from it, and result.yaml, each readable
// whenever the run is killed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hairl/io/metrics.h"

namespace hairl {

class RunRecord {
 public:
  // Opens `metrics` with `columns`; a run resumed from its state at
  // iteration `resume_after` drops the rows after it (CsvLog). Throws
  // std::runtime_error for a metrics file of other columns.
  RunRecord(std::string metrics, std::string curve, std::string result,
            const std::vector<std::string>& columns, int64_t resume_after = -1);

  // Throws std::runtime_error when the row cannot be written.
  void row(const std::vector<double>& values) { log_.row(values); }
  // Redraws curve.png from metrics.csv (eval_return and train_return
  // against env_steps; `demo_return`, when finite, dashed). A run goes on
  // without it when gnuplot is missing.
  void plot(const std::string& title, double demo_return) const;
  // Writes result.yaml atomically.
  void write_result(const std::string& yaml) const;

 private:
  std::string metrics_, curve_, result_;
  CsvLog log_;
};

}  // namespace hairl
