// Shared by the trainer's tests: small configurations, scripted demos and
// run-folder helpers.
#pragma once

#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "../test_helpers.h"
#include "hairl/il/trainer.h"

namespace hairl {
namespace test {

// Demos from a fixed open-loop gait: enough for the trainer's mechanics.
inline Demonstrations scripted_demos(const std::string& task_name, int episodes,
                                     int length) {
  const test::TaskFixture f = test::load_task(task_name);
  Env env(f.model, f.task, 7);
  Demonstrations demos;
  demos.task = task_name;
  demos.observation_size = env.observation_size();
  demos.action_size = env.action_size();
  for (int e = 0; e < episodes; ++e) {
    DemoEpisode episode;
    std::vector<Eigen::VectorXd> obs, act;
    std::vector<double> rewards;
    env.reset();
    for (int t = 0; t < length; ++t) {
      Eigen::VectorXd a(env.action_size());
      for (int i = 0; i < a.size(); ++i) a[i] = 0.5 * std::sin(0.3 * t + i);
      obs.push_back(env.observation());
      act.push_back(a);
      const EnvStep step = env.step(a);
      rewards.push_back(step.reward);
      if (step.done()) break;
    }
    episode.observations.resize(obs.size(), demos.observation_size);
    episode.actions.resize(obs.size(), demos.action_size);
    episode.rewards.resize(obs.size());
    for (size_t t = 0; t < obs.size(); ++t) {
      episode.observations.row(t) = obs[t];
      episode.actions.row(t) = act[t];
      episode.rewards[t] = rewards[t];
    }
    episode.source = "scripted#" + std::to_string(e);
    demos.episodes.push_back(std::move(episode));
  }
  return demos;
}

inline TrainerConfig tiny_config(const std::string& algo) {
  TrainerConfig c;
  c.algo = algo;
  // The paper's settings, which the learning tests' margins were measured
  // at: no warm start, no accuracy gate, a fixed std bound of 1, lr 3e-4,
  // tau 1.
  c.airl_temperature = 1.0;
  c.bc_pretrain_epochs = 0;
  c.discriminator_max_accuracy = 1.0;
  c.log_std_max_drop = 0.0;
  c.policy.log_std_init = 0.0;
  c.policy.log_std_max = 0.0;
  c.ppo.lr_high = c.ppo.lr_low = c.ppo.lr_critic = 3e-4;
  c.iterations = 4;
  c.demo_steps = 0;
  c.ppo.envs = 2;
  c.ppo.steps = 64;
  c.ppo.epochs = 2;
  c.ppo.minibatch = 64;
  c.discriminator_every = 2;
  c.discriminator_epochs = 2;
  c.discriminator_minibatch = 64;
  c.discriminator.hidden = {32};
  c.posterior.hidden = 16;
  c.posterior_epochs = 2;
  c.bc_epochs = 2;
  c.eval_every = 2;
  c.eval_episodes = 1;
  c.checkpoint_every = 2;
  return c;
}

inline std::string fresh_dir(const std::string& name) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("hairl_test_" + name))
          .string();
  std::filesystem::remove_all(dir);
  return dir;
}

// A demo matrix as a float tensor (a copy).
inline torch::Tensor demo_tensor(const DemoMatrix& m) {
  return torch::from_blob(const_cast<double*>(m.data()), {m.rows(), m.cols()},
                          torch::kDouble)
      .to(torch::kFloat);
}

// What validate() refuses the config with; empty when it accepts it (so
// every find below fails then).
inline std::string refusal(const TrainerConfig& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

inline std::string read_all(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace test
}  // namespace hairl

namespace hairl {
// The trainer tests name the fixtures without their namespace.
using test::demo_tensor;
using test::fresh_dir;
using test::read_all;
using test::refusal;
using test::scripted_demos;
using test::tiny_config;
}  // namespace hairl
