#include "hairl/rl/reward_scaler.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>

namespace hairl {

RewardScaler::RewardScaler(int envs, double gamma, double clip)
    : envs_(envs), gamma_(gamma), clip_(clip), discounted_(envs, 0.0) {}

torch::Tensor RewardScaler::scale(const torch::Tensor& rewards,
                                  const torch::Tensor& episode_end, int steps) {
  const torch::Tensor r = rewards.to(torch::kDouble).contiguous();
  const torch::Tensor end = episode_end.to(torch::kBool).contiguous();
  const double* pr = r.data_ptr<double>();
  const bool* pend = end.data_ptr<bool>();
  // Statistics of the discounted returns seen in this batch, merged into
  // the running ones (Chan et al.), before scaling.
  std::vector<double> returns(steps * envs_);
  for (int t = 0; t < steps; ++t) {
    for (int b = 0; b < envs_; ++b) {
      const int i = t * envs_ + b;
      discounted_[b] = discounted_[b] * gamma_ + pr[i];
      returns[i] = discounted_[b];
      if (pend[i]) discounted_[b] = 0.0;
    }
  }
  double batch_mean = 0.0;
  for (double x : returns) batch_mean += x;
  batch_mean /= returns.size();
  double batch_var = 0.0;
  for (double x : returns) batch_var += (x - batch_mean) * (x - batch_mean);
  batch_var /= returns.size();
  const double n = returns.size(), total = count_ + n;
  const double delta = batch_mean - mean_;
  var_ = (var_ * count_ + batch_var * n + delta * delta * count_ * n / total) /
         total;
  mean_ += delta * n / total;
  count_ = total;

  const double std = std::sqrt(var_ + 1e-8);
  torch::Tensor scaled = torch::empty({steps * envs_}, torch::kDouble);
  double* ps = scaled.data_ptr<double>();
  for (int i = 0; i < steps * envs_; ++i) {
    ps[i] = std::clamp(pr[i] / std, -clip_, clip_);
  }
  return scaled.to(torch::kFloat);
}

void RewardScaler::save(torch::serialize::OutputArchive& archive) const {
  // from_blob, not torch::tensor: that would round doubles to float.
  std::vector<double> statistics = {mean_, var_, count_};
  archive.write("reward_discounted",
                torch::from_blob(const_cast<double*>(discounted_.data()),
                                 {envs_}, torch::kDouble)
                    .clone());
  archive.write(
      "reward_statistics",
      torch::from_blob(statistics.data(), {3}, torch::kDouble).clone());
}

void RewardScaler::load(torch::serialize::InputArchive& archive) {
  torch::Tensor discounted, statistics;
  archive.read("reward_discounted", discounted);
  archive.read("reward_statistics", statistics);
  if (discounted.numel() != envs_ || statistics.numel() != 3) {
    throw std::invalid_argument(
        "reward scaler state is for another number of environments");
  }
  discounted = discounted.to(torch::kDouble).contiguous();
  statistics = statistics.to(torch::kDouble).contiguous();
  discounted_.assign(discounted.data_ptr<double>(),
                     discounted.data_ptr<double>() + envs_);
  mean_ = statistics.data_ptr<double>()[0];
  var_ = statistics.data_ptr<double>()[1];
  count_ = statistics.data_ptr<double>()[2];
}

}  // namespace hairl
