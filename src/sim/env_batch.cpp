#include "hairl/sim/env_batch.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hairl {

EnvBatch::EnvBatch(ModelPtr model, std::shared_ptr<const Task> task, int count,
                   uint64_t seed, int threads, int first_index)
    : pool_(std::max(1, std::min(threads, count))) {
  if (count < 1) {
    throw std::invalid_argument(
        "an environment batch needs at least 1 "
        "environment, got " +
        std::to_string(count));
  }
  for (int i = 0; i < count; ++i) {
    envs_.push_back(
        std::make_unique<Env>(model, task, derive_seed(seed, first_index + i)));
  }
  observations_.setZero(count, observation_size());
  last_.rewards.setZero(count);
  last_.terminated.assign(count, false);
  last_.truncated.assign(count, false);
  last_.final_observations.setZero(count, observation_size());
}

const RowMatrix& EnvBatch::reset() {
  pool_.parallel_for(
      size(), [this](int i) { observations_.row(i) = envs_[i]->reset(); });
  return observations_;
}

const BatchStep& EnvBatch::step(const Eigen::Ref<const RowMatrix>& actions) {
  if (actions.rows() != size() || actions.cols() != action_size()) {
    throw std::invalid_argument(
        "batch actions are " + std::to_string(actions.rows()) + " x " +
        std::to_string(actions.cols()) + "; expected " +
        std::to_string(size()) + " x " + std::to_string(action_size()) +
        " (one row per environment)");
  }
  for (int i = 0; i < size(); ++i) {
    envs_[i]->check_action(actions.row(i).transpose());
  }
  // Each environment writes its own rows only; std::vector<bool> packs its
  // elements into shared words, so the flags are gathered afterwards.
  std::vector<EnvStep> results(size());
  pool_.parallel_for(size(), [&](int i) {
    Env& env = *envs_[i];
    if (env.episode_done()) env.reset();  // a batch never idles
    results[i] = env.step(actions.row(i).transpose());
    last_.rewards[i] = results[i].reward;
    if (results[i].done()) {
      last_.final_observations.row(i) = env.observation();
      env.reset();
    }
    observations_.row(i) = env.observation();
  });
  for (int i = 0; i < size(); ++i) {
    last_.terminated[i] = results[i].terminated;
    last_.truncated[i] = results[i].truncated;
  }
  return last_;
}

std::vector<EnvState> EnvBatch::state() const {
  std::vector<EnvState> states;
  for (const auto& env : envs_) states.push_back(env->state());
  return states;
}

void EnvBatch::set_state(const std::vector<EnvState>& states) {
  if (states.size() != envs_.size()) {
    throw std::invalid_argument(
        "batch state has " + std::to_string(states.size()) +
        " environments; expected " + std::to_string(envs_.size()));
  }
  // Every state is checked before any is applied: a bad one changes nothing.
  for (int i = 0; i < size(); ++i) envs_[i]->check_state(states[i]);
  for (int i = 0; i < size(); ++i) {
    envs_[i]->set_state(states[i]);
    observations_.row(i) = envs_[i]->observation();
  }
}

}  // namespace hairl
