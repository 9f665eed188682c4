// hairl_demos: inspects demonstration bags.
//
//   hairl_demos info BAG... [--task NAME] [--csv FILE]
//
// Prints episodes, steps, return statistics, option label coverage, task
// and sizes, and what loading dropped; --csv writes one row per step
// (episode, step, option, reward, observation..., action...).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "arguments.h"
#include "hairl/ros/demo_bag.h"

namespace {
constexpr char kUsage[] =
    "usage: hairl_demos info BAG... [--task NAME] [--csv FILE]\n";
int usage() { return hairl::refuse_with_usage(kUsage); }
}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) {
    return hairl::show_usage(kUsage);
  }
  if (argc < 3 || std::string(argv[1]) != "info") return usage();
  std::vector<std::string> bags;
  std::string task, csv;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--task" || arg == "--csv") {
      if (i + 1 >= argc) return usage();
      (arg == "--task" ? task : csv) = argv[++i];
    } else {
      bags.push_back(arg);
    }
  }
  if (bags.empty()) return usage();
  try {
    hairl::DemoLoadReport report;
    const hairl::Demonstrations demos =
        hairl::load_demo_bags(bags, task, &report);
    std::vector<double> returns;
    std::vector<int> lengths;
    for (const auto& e : demos.episodes) {
      returns.push_back(e.total_reward());
      lengths.push_back(e.length());
    }
    double mean = 0, var = 0;
    for (double r : returns) mean += r / returns.size();
    for (double r : returns) var += (r - mean) * (r - mean) / returns.size();
    std::printf("task:         %s (%d observations, %d actions)\n",
                demos.task.c_str(), demos.observation_size, demos.action_size);
    std::printf("bags:         %zu\n", bags.size());
    std::printf("episodes:     %zu\n", demos.episodes.size());
    std::printf("steps:        %zu (length %d to %d)\n", demos.steps(),
                *std::min_element(lengths.begin(), lengths.end()),
                *std::max_element(lengths.begin(), lengths.end()));
    std::printf("return:       %.2f +- %.2f (min %.2f, max %.2f)\n", mean,
                std::sqrt(var),
                *std::min_element(returns.begin(), returns.end()),
                *std::max_element(returns.begin(), returns.end()));
    std::printf("option labels: %.1f %% of steps%s\n",
                100 * demos.label_coverage(),
                demos.annotated() ? " (annotated: the E-step is skipped)" : "");
    if (report.repeats_dropped > 0) {
      std::printf("repeats:      %d repeated observation(s) ignored\n",
                  report.repeats_dropped);
    }
    for (const auto& w : report.warnings)
      std::printf("warning:      %s\n", w.c_str());
    if (!csv.empty()) {
      std::ofstream out(csv);
      out << "episode,step,option,reward";
      for (int i = 0; i < demos.observation_size; ++i) out << ",obs" << i;
      for (int i = 0; i < demos.action_size; ++i) out << ",act" << i;
      out << "\n";
      out.precision(10);
      for (size_t e = 0; e < demos.episodes.size(); ++e) {
        const auto& ep = demos.episodes[e];
        for (int t = 0; t < ep.length(); ++t) {
          out << e << "," << t << ","
              << (ep.options.empty() ? -1 : ep.options[t]) << ","
              << ep.rewards[t];
          for (int i = 0; i < demos.observation_size; ++i)
            out << "," << ep.observations(t, i);
          for (int i = 0; i < demos.action_size; ++i)
            out << "," << ep.actions(t, i);
          out << "\n";
        }
      }
      if (!out) throw std::runtime_error("cannot write '" + csv + "'");
      std::printf("csv:          %s\n", csv.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hairl_demos: %s\n", e.what());
    return 1;
  }
  return 0;
}
