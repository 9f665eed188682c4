// Many environments of one task on one mjModel, stepped together, for
// rollouts with batched policy inference.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "hairl/core/thread_pool.h"
#include "hairl/sim/env.h"

namespace hairl {

using RowMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// What one batch step produced, row i for environment i. An environment whose
// episode ended is reset at once: observations() then holds the new
// episode's first observation, and final_observations row i the last one of
// the episode that ended (for bootstrapping a truncated episode).
struct BatchStep {
  Eigen::VectorXd rewards;
  std::vector<bool> terminated;
  std::vector<bool> truncated;
  RowMatrix final_observations;
};

class EnvBatch {
 public:
  // Environment i is an Env seeded derive_seed(seed, first_index + i), so a
  // batch cut in parts (rollout slices) seeds its environments as the whole
  // would. `threads` step the environments in fixed slices, each environment
  // on its own mjData and random stream, so results do not depend on the
  // thread count.
  EnvBatch(ModelPtr model, std::shared_ptr<const Task> task, int count,
           uint64_t seed, int threads = 1, int first_index = 0);

  // Resets every environment; returns the first observations.
  const RowMatrix& reset();
  // Row i of `actions` goes to environment i. Throws std::invalid_argument
  // (before stepping anything) for a wrong shape or a non-finite value.
  const BatchStep& step(const Eigen::Ref<const RowMatrix>& actions);

  const RowMatrix& observations() const { return observations_; }
  int size() const { return static_cast<int>(envs_.size()); }
  int threads() const { return pool_.threads(); }
  int observation_size() const { return envs_.front()->observation_size(); }
  int action_size() const { return envs_.front()->action_size(); }
  const Env& env(int i) const { return *envs_[i]; }

  std::vector<EnvState> state() const;
  // Throws std::invalid_argument (changing nothing) unless `states` has one
  // fitting state per environment.
  void set_state(const std::vector<EnvState>& states);

 private:
  std::vector<std::unique_ptr<Env>> envs_;
  ThreadPool pool_;
  RowMatrix observations_;
  BatchStep last_;
};

}  // namespace hairl
