// Policy samples of earlier discriminator updates, kept for the later ones
// (TrainerConfig::discriminator_replay): a uniform sample (a reservoir) of
// every rollout step offered so far, so that the discriminator keeps telling
// apart what earlier policies did and the learned reward does not forget a
// behaviour once the policy has left it (AIRL's "fusion" of past policies'
// samples). Observations are kept raw: the replay is normalised with the
// policy's statistics of the update that draws it, as the demos are.
#pragma once

#include <torch/types.h>

#include <cstdint>

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

namespace hairl {

struct Rollout;

struct ReplaySamples {
  torch::Tensor raw_observations;  // (N, D) float
  torch::Tensor raw_successors;    // (N, D) float: S_{t+1}
  torch::Tensor ended;             // (N) bool: terminated, h(S_{t+1}) is 0
  torch::Tensor prev_options;      // (N) long
  torch::Tensor options;           // (N) long
  torch::Tensor actions;           // (N, A) float, as sampled
  torch::Tensor executed;          // (N, A) float, clipped to the controls

  int64_t rows() const { return raw_observations.size(0); }
  ReplaySamples select(const torch::Tensor& index) const;
};

class DiscriminatorReplay {
 public:
  // Keeps up to `capacity` (>= 1) samples of D-dimensional observations and
  // A-dimensional actions.
  DiscriminatorReplay(int64_t capacity, int observation_size, int action_size);

  int64_t size() const { return kept_.rows(); }
  // Steps offered so far; each is kept with probability capacity / offered.
  int64_t offered() const { return offered_; }
  // min(rows, size()) distinct samples, drawn uniformly (an empty replay
  // draws nothing from `generator`).
  ReplaySamples draw(int64_t rows, at::Generator& generator) const;
  // Offers the rollout's steps whose successor it holds raw (all but the
  // last step and steps cut by the time limit), their clipped actions
  // `executed`.
  void offer(const Rollout& rollout, const torch::Tensor& executed,
             at::Generator& generator);

  void save(torch::serialize::OutputArchive& archive) const;
  // Throws std::runtime_error naming what is wrong unless the archive holds
  // a replay of this one's sizes and capacity.
  void load(torch::serialize::InputArchive& archive);

 private:
  int64_t capacity_;
  int64_t offered_ = 0;
  ReplaySamples kept_;
};

}  // namespace hairl
