// The demonstrations a run trains on, as tensors: whole episodes chosen in a
// seeded order, packed episode after episode.
#pragma once

#include <torch/types.h>

#include <cstdint>
#include <vector>

#include "hairl/il/demonstrations.h"
#include "hairl/rl/segments.h"

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

namespace hairl {

class ControlLimits;

struct DemoBatch {
  // Raw observations (N, D), float64, and actions (N, A) clipped to the
  // control range: the robot executed the clipped action, and an expert's
  // unclipped means (Hopper's reach 4) would let a discriminator tell it
  // from any policy by values that change nothing in the simulation.
  torch::Tensor observations, actions;
  // The demonstrator's option labels (N, long): `labels` to train on,
  // `true_labels` to score the E-step against; undefined when absent.
  torch::Tensor labels, true_labels;
  Segments segments;  // one per episode
  // Per episode: ended by termination (else the time limit cut it).
  std::vector<bool> episode_terminated;
  double mean_return = NAN;  // NaN when the demos have no rewards

  int64_t steps() const { return observations.size(0); }
  int64_t terminations() const;
  size_t episodes() const { return segments.lengths.size(); }
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);
};

// One demo episode as tensors, for what looks at episodes one by one
// (Viterbi labels, a learned reward's scores): its raw observations (T, D)
// float64 and its actions (T, A) float, as recorded (unclipped), and the
// episode as one sequence.
struct EpisodeTensors {
  torch::Tensor observations, actions;
  Segments whole;
};
EpisodeTensors episode_tensors(const DemoEpisode& episode);

// Whole episodes of `demos`, shuffled by `seed`, until `max_steps` steps
// (0: all). With `options` > 0 and annotated demos their labels (each in
// 0..options-1) become `labels`, or `true_labels` with `check_labels`.
// Throws std::invalid_argument for no episode, an empty one, a label out of
// range or a non-finite value.
DemoBatch select_demos(const Demonstrations& demos, uint64_t max_steps,
                       uint64_t seed, int options, bool check_labels,
                       const ControlLimits& limits);

}  // namespace hairl
