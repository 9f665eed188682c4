// The learning curve of a run as a PNG, drawn by gnuplot from metrics.csv.
#pragma once

#include <string>

namespace hairl {

// Plots eval_return (and train_return) against env_steps (or iteration when
// no environment was stepped), with the demos' return as a dashed line when
// it is finite. Writes `png` atomically. Returns false, with the reason in
// `error`, when gnuplot is missing or fails: a run goes on without its plot.
bool plot_learning_curve(const std::string& csv, const std::string& png,
                         const std::string& title, double demo_return,
                         std::string* error);

}  // namespace hairl
