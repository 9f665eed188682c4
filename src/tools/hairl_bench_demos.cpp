// Demonstration loading benchmark: writes a bag of STEPS Hopper steps in
// 1000-step lockstep episodes, then times load_demo_bags on it.
//
//   hairl_bench_demos [--steps 1000000] [--bag PATH]
#include <cstdio>
#include <filesystem>
#include <string>

#include "arguments.h"
#include "hairl/core/stopwatch.h"
#include "hairl/ros/demo_bag.h"

namespace {
constexpr char kUsage[] = "usage: hairl_bench_demos [--steps N] [--bag PATH]\n";
}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) return hairl::show_usage(kUsage);
  int64_t steps = 1000000;
  std::string bag =
      (std::filesystem::temp_directory_path() /
       ("hairl_bench_demos_" + std::to_string(::getpid()) + ".bag"))
          .string();
  for (int i = 1; i < argc; i += 2) {
    const std::string flag = argv[i];
    try {
      if (i + 1 >= argc) throw std::invalid_argument(flag + " has no value");
      if (flag == "--steps") {
        steps = hairl::integer_argument(flag, argv[i + 1], 1);
      } else if (flag == "--bag") {
        bag = argv[i + 1];
      } else {
        throw std::invalid_argument("unknown option " + flag);
      }
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "hairl_bench_demos: %s\n", e.what());
      return hairl::refuse_with_usage(kUsage);
    }
  }
  const int length = 1000;
  const auto write_start = hairl::Clock::now();
  {
    hairl::DemoBagWriter writer(bag);
    hairl::DemoInfo info;
    info.task = "hopper";
    info.observation_dim = 11;
    info.action_dim = 3;
    info.dt = 0.008;
    ros::Time clock(1.0);
    writer.write(clock, info);
    for (long e = 0; e * length < steps; ++e) {
      for (int t = 0; t <= length; ++t) {
        hairl::Observation o;
        o.header.stamp = clock;
        o.episode = e + 1;
        o.step = t;
        o.reward = t ? 1.0 : 0.0;
        o.observation.assign(11, 0.001 * t);
        o.truncated = t == length;
        writer.write(clock, o);
        if (t < length) {
          hairl::Action a;
          a.header.stamp = clock;
          a.action.assign(3, 0.1);
          a.option = -1;
          writer.write(clock, a);
        }
        clock += ros::Duration(0.008);
      }
    }
    writer.close();
  }
  const double write_s = hairl::seconds_since(write_start);
  const auto start = hairl::Clock::now();
  const hairl::Demonstrations demos = hairl::load_demo_bags({bag}, "hopper");
  const double load_s = hairl::seconds_since(start);
  std::printf(
      "demonstration bag of %zu Hopper steps (%zu episodes, %.0f MB; written "
      "in %.1f s)\n",
      demos.steps(), demos.episodes.size(),
      std::filesystem::file_size(bag) / 1e6, write_s);
  std::printf("%-44s %10.2f s   target < 5 s: %s\n", "load_demo_bags", load_s,
              load_s < 5.0 ? "met" : "NOT met");
  std::filesystem::remove(bag);
  return 0;
}
