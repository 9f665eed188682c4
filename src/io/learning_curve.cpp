#include "hairl/io/learning_curve.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hairl {

namespace {
// gnuplot's string quoting: single quotes, doubled inside.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

bool has_env_steps(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::string last;
  while (std::getline(in, line)) last = line;
  std::istringstream fields(last);
  std::string iteration, steps;
  std::getline(fields, iteration, ',');
  std::getline(fields, steps, ',');
  return !steps.empty() && std::atof(steps.c_str()) > 0;
}
}  // namespace

bool plot_learning_curve(const std::string& csv, const std::string& png,
                         const std::string& title, double demo_return,
                         std::string* error) {
  const std::string partial = png + ".partial";
  const bool steps = has_env_steps(csv);
  std::ostringstream script;
  script << "set terminal pngcairo size 900,540 noenhanced\n"
         << "set output " << quoted(partial) << "\n"
         << "set datafile separator ','\n"
         << "set datafile missing 'nan'\n"
         << "set key autotitle columnhead bottom right\n"
         << "set title " << quoted(title) << "\n"
         << "set xlabel " << quoted(steps ? "environment steps" : "iteration")
         << "\nset ylabel 'return'\nset grid\n";
  const std::string x = steps ? "'env_steps'" : "'iteration'";
  script << "plot " << quoted(csv) << " using (column(" << x
         << ")):(column('train_return')) with lines lc rgb '#9ecae1' title "
            "'training episodes', "
         << quoted(csv) << " using (column(" << x
         << ")):(column('eval_return')) with linespoints pt 7 ps 0.5 lc rgb "
            "'#08519c' title 'evaluation (deterministic)'";
  if (std::isfinite(demo_return)) {
    script << ", " << demo_return
           << " with lines dt 2 lc rgb '#a50f15' title 'demonstrations'";
  }
  script << "\n";
  FILE* gnuplot = popen("gnuplot >/dev/null 2>&1", "w");
  if (gnuplot == nullptr) {
    if (error) *error = "cannot start gnuplot";
    return false;
  }
  const std::string text = script.str();
  std::fwrite(text.data(), 1, text.size(), gnuplot);
  const int status = pclose(gnuplot);
  std::error_code ec;
  if (status != 0 || !std::filesystem::exists(partial, ec)) {
    if (error) {
      *error = "gnuplot failed (exit status " + std::to_string(status) +
               "); is gnuplot installed?";
    }
    std::filesystem::remove(partial, ec);
    return false;
  }
  std::filesystem::rename(partial, png, ec);
  if (ec) {
    if (error) *error = "cannot write " + png + ": " + ec.message();
    return false;
  }
  return true;
}

}  // namespace hairl
