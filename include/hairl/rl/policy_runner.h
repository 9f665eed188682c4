// A checkpointed policy acting one observation at a time: what a deployed
// robot (policy_node) needs, behind a header free of LibTorch.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

namespace hairl {

struct Decision {
  Eigen::VectorXd action;        // unclipped (the simulator clamps)
  int option = 0;                // the option that chose it
  Eigen::VectorXd option_probs;  // pi_theta(. | S, Z_prev), N values
};

class PolicyRunner {
 public:
  // Throws CheckpointError (a std::runtime_error) naming what is wrong.
  explicit PolicyRunner(const std::string& checkpoint_path, uint64_t seed = 0);
  ~PolicyRunner();
  PolicyRunner(PolicyRunner&&) noexcept;
  PolicyRunner& operator=(PolicyRunner&&) noexcept;

  // Throws std::invalid_argument for a wrong length or a non-finite value.
  Decision act(const Eigen::VectorXd& observation);
  // The next act() is an episode's first step (previous option: the dummy).
  void start_episode();

  void set_deterministic(bool deterministic);
  bool deterministic() const;
  // Forces the low level to `option`; -1 releases the lock. Throws
  // std::out_of_range outside -1..N-1.
  void lock_option(int option);
  int locked_option() const;

  const std::string& task() const;
  const std::string& checkpoint_path() const;
  int observation_size() const;
  int action_size() const;
  int num_options() const;
  uint64_t training_steps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hairl
