// Reward scaling by the running standard deviation of the discounted return
// (as stable-baselines3's VecNormalize): keeps PPO's value targets near unit
// scale whatever the task's reward magnitude.
#pragma once

#include <torch/types.h>

#include <vector>

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

namespace hairl {

class RewardScaler {
 public:
  RewardScaler(int envs, double gamma, double clip = 10.0);
  // rewards (T*B), episode_end (T*B) time-major; returns scaled rewards and
  // updates the statistics.
  torch::Tensor scale(const torch::Tensor& rewards,
                      const torch::Tensor& episode_end, int steps);

  void save(torch::serialize::OutputArchive& archive) const;
  // Throws std::invalid_argument for a state of another number of envs.
  void load(torch::serialize::InputArchive& archive);

 private:
  int envs_;
  double gamma_, clip_;
  std::vector<double> discounted_;  // per environment
  double mean_ = 0.0, var_ = 1.0, count_ = 0.0;
};

}  // namespace hairl
