// Policy inference benchmark: batch-1 latency of the hierarchical (SA) and
// flat policies through PolicyRunner, as a deployed robot calls them.
//
//   hairl_bench_policy [--calls 20000]
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "arguments.h"
#include "hairl/io/checkpoint.h"
#include "hairl/nn/threads.h"
#include "hairl/rl/policy_runner.h"

namespace {

constexpr char kUsage[] = "usage: hairl_bench_policy [--calls N]\n";
double median_latency_us(hairl::PolicyRunner& runner, int calls) {
  Eigen::VectorXd obs = Eigen::VectorXd::Random(runner.observation_size());
  for (int i = 0; i < 200; ++i) runner.act(obs);  // warm up
  std::vector<double> us;
  us.reserve(calls);
  for (int i = 0; i < calls; ++i) {
    obs[i % obs.size()] += 1e-3;
    const auto start = std::chrono::steady_clock::now();
    runner.act(obs);
    us.push_back(std::chrono::duration<double, std::micro>(
                     std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::nth_element(us.begin(), us.begin() + calls / 2, us.end());
  return us[calls / 2];
}
}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) return hairl::show_usage(kUsage);
  int calls = 20000;
  if (argc == 3 && std::string(argv[1]) == "--calls") {
    try {
      calls = static_cast<int>(hairl::integer_argument("--calls", argv[2], 1));
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "hairl_bench_policy: %s\n", e.what());
      return 2;
    }
  } else if (argc != 1) {
    return hairl::refuse_with_usage(kUsage);
  }
  hairl::set_compute_threads(1);
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("hairl_bench_policy_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::printf(
      "batch-1 inference through PolicyRunner (Hopper sizes, median of %d "
      "calls)\n",
      calls);
  std::printf("%-44s %12s %10s\n", "policy", "latency (us)", "target");
  for (const hairl::PolicyKind kind :
       {hairl::PolicyKind::kOption, hairl::PolicyKind::kFlat}) {
    const bool option = kind == hairl::PolicyKind::kOption;
    hairl::PolicyConfig config;  // the defaults: the paper's sizes
    config.kind = kind;
    hairl::Policy policy = hairl::make_policy(11, 3, config);
    const std::string path = dir + "/" + enum_name(kind) + ".pt";
    hairl::save_policy(path, "hopper", *policy, 0);
    hairl::PolicyRunner runner(path);
    for (bool deterministic : {true, false}) {
      runner.set_deterministic(deterministic);
      char label[96];
      std::snprintf(label, sizeof(label), "%s (N = %d), %s",
                    option ? "hierarchical SA" : "flat MLP",
                    runner.num_options(),
                    deterministic ? "deterministic" : "sampling");
      std::printf("%-44s %12.1f %10s\n", label,
                  median_latency_us(runner, calls), option ? "< 100" : "");
    }
  }
  std::filesystem::remove_all(dir);
  return 0;
}
