// hairl_import: converts the demonstration files of the public H-AIRL and
// Option-GAIL implementations (torch.save pickles of a list of (s, a, r) or
// (s, c, a, r) tuples) into a hairl demonstration bag.
//
//   hairl_import INPUT.torch OUTPUT.bag [--task NAME] [--models DIR]
#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "arguments.h"
#include "hairl/core/text.h"
#include "hairl/ros/demo_bag.h"
#include "hairl/sim/model.h"
#include "hairl/sim/task.h"

namespace {

constexpr char kUsage[] =
    "usage: hairl_import INPUT.torch OUTPUT.bag [--task NAME] "
    "[--models DIR] [--force]\n"
    "  (an existing OUTPUT.bag is kept unless --force)\n";
int usage() { return hairl::refuse_with_usage(kUsage); }

// The task whose observation and action sizes these are.
std::string guess_task(int64_t obs, int64_t act, const std::string& models) {
  for (const auto& name : hairl::task_names()) {
    auto task = hairl::make_task(name);
    if (task->base_task() != name) continue;  // a variant's dynamics
    auto model = hairl::load_model(models + "/" + task->model_file());
    if (task->observation_size(*model) == obs && model->nu == act) return name;
  }
  throw std::invalid_argument("no task has " + std::to_string(obs) +
                              " observations and " + std::to_string(act) +
                              " actions; pass --task");
}

}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) {
    return hairl::show_usage(kUsage);
  }
  if (argc < 3) return usage();
  const std::string input = argv[1], output = argv[2];
  std::string task_name, models = HAIRL_MODEL_DIR;
  bool force = false;
  for (int i = 3; i < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--force") {
      force = true;
      --i;  // a flag without a value
      continue;
    }
    if (i + 1 >= argc) return usage();
    if (flag == "--task") {
      task_name = argv[i + 1];
    } else if (flag == "--models") {
      models = argv[i + 1];
    } else {
      return usage();
    }
  }
  try {
    if (!force && std::filesystem::exists(output)) {
      throw std::invalid_argument("'" + output +
                                  "' exists; pass --force to replace it");
    }
    std::ifstream in(input, std::ios::binary);
    if (!in) throw std::invalid_argument("cannot read '" + input + "'");
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    c10::IValue value;
    try {
      value = torch::pickle_load(bytes);
    } catch (const c10::Error& e) {
      // LibTorch's message goes on with a C++ backtrace: its first line.
      throw std::invalid_argument(
          "'" + input + "' is not a torch.save pickle LibTorch can read (" +
          hairl::first_line(e.what_without_backtrace()) + ")");
    }
    if (!value.isList()) {
      throw std::invalid_argument("'" + input +
                                  "' holds no list of trajectories");
    }
    const auto trajectories = value.toListRef();
    if (trajectories.empty()) {
      throw std::invalid_argument("'" + input + "' holds no trajectory");
    }

    std::unique_ptr<hairl::Task> task;
    hairl::ModelPtr model;
    hairl::Demonstrations demos;
    std::vector<double> returns;
    size_t steps = 0;
    for (size_t e = 0; e < trajectories.size(); ++e) {
      const std::string where = input + ", trajectory " + std::to_string(e);
      if (!trajectories[e].isTuple()) {
        throw std::invalid_argument(where + " is not a tuple");
      }
      const auto& parts = trajectories[e].toTupleRef().elements();
      if (parts.size() != 3 && parts.size() != 4) {
        throw std::invalid_argument(
            where + " has " + std::to_string(parts.size()) +
            " parts; expected (s, a, r) or (s, c, a, r)");
      }
      for (const auto& p : parts) {
        if (!p.isTensor())
          throw std::invalid_argument(where + ": a part is not a tensor");
      }
      const torch::Tensor s = parts[0].toTensor().to(torch::kDouble);
      const torch::Tensor c =
          parts.size() == 4 ? parts[1].toTensor() : torch::Tensor();
      const torch::Tensor a =
          parts[parts.size() - 2].toTensor().to(torch::kDouble);
      const torch::Tensor r =
          parts.back().toTensor().reshape({-1}).to(torch::kDouble);
      const int64_t length = s.size(0);
      if (s.dim() != 2 || a.dim() != 2 || a.size(0) != length ||
          r.size(0) != length) {
        throw std::invalid_argument(where +
                                    ": s, a and r must have one row per step");
      }
      if (!task) {
        if (task_name.empty())
          task_name = guess_task(s.size(1), a.size(1), models);
        task = hairl::make_task(task_name);
        model = hairl::load_model(models + "/" + task->model_file());
        if (task->observation_size(*model) != s.size(1) ||
            model->nu != a.size(1)) {
          throw std::invalid_argument(
              where + " has " + std::to_string(s.size(1)) +
              " observations and " + std::to_string(a.size(1)) + " actions; " +
              task_name + " has " +
              std::to_string(task->observation_size(*model)) + " and " +
              std::to_string(model->nu));
        }
        demos.task = task_name;
        demos.observation_size = static_cast<int>(s.size(1));
        demos.action_size = static_cast<int>(a.size(1));
      }
      if (s.size(1) != demos.observation_size ||
          a.size(1) != demos.action_size) {
        throw std::invalid_argument(where +
                                    " has other sizes than trajectory 0");
      }
      if (!s.isfinite().all().item<bool>()) {
        throw std::invalid_argument(where + ": non-finite observation");
      }
      hairl::DemoEpisode episode;
      episode.observations.resize(length, demos.observation_size);
      episode.actions.resize(length, demos.action_size);
      episode.rewards.resize(length);
      std::copy_n(s.contiguous().data_ptr<double>(), s.numel(),
                  episode.observations.data());
      std::copy_n(a.contiguous().data_ptr<double>(), a.numel(),
                  episode.actions.data());
      std::copy_n(r.contiguous().data_ptr<double>(), length,
                  episode.rewards.data());
      if (c.defined()) {
        // One label per step, or one more (a leading initial option).
        const torch::Tensor labels = c.reshape({-1}).to(torch::kLong);
        const int64_t offset = labels.size(0) == length + 1 ? 1 : 0;
        for (int64_t t = 0; t < length; ++t) {
          episode.options.push_back(labels[t + offset].item<int>());
        }
      }
      // The files keep no final state: an episode shorter than the horizon
      // ended by termination.
      episode.terminated = length < task->horizon();
      returns.push_back(episode.total_reward());
      steps += length;
      demos.episodes.push_back(std::move(episode));
    }
    hairl::write_demo_bag(output, demos,
                          model->opt.timestep * task->frame_skip(),
                          "hairl_import " + input);
    double mean = 0, var = 0;
    for (double x : returns) mean += x / returns.size();
    for (double x : returns) var += (x - mean) * (x - mean) / returns.size();
    std::printf(
        "hairl_import: %zu trajectories, %zu steps of %s, return %.2f +- %.2f "
        "(min %.2f, max %.2f) -> %s\n",
        returns.size(), steps, task_name.c_str(), mean, std::sqrt(var),
        *std::min_element(returns.begin(), returns.end()),
        *std::max_element(returns.begin(), returns.end()), output.c_str());
  } catch (const std::exception& e) {
    std::remove((output + ".active").c_str());  // nothing half-written stays
    std::fprintf(stderr, "hairl_import: %s\n", e.what());
    return 1;
  }
  return 0;
}
