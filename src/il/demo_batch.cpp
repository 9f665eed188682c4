#include "hairl/il/demo_batch.h"

#include <torch/torch.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "hairl/core/random.h"
#include "hairl/rl/collector.h"

namespace hairl {

EpisodeTensors episode_tensors(const DemoEpisode& episode) {
  const int64_t length = episode.length();
  EpisodeTensors t;
  t.observations =
      torch::from_blob(const_cast<double*>(episode.observations.data()),
                       {length, episode.observations.cols()}, torch::kDouble)
          .clone();
  t.actions = torch::from_blob(const_cast<double*>(episode.actions.data()),
                               {length, episode.actions.cols()}, torch::kDouble)
                  .to(torch::kFloat);
  t.whole.starts = {0};
  t.whole.lengths = {length};
  return t;
}

DemoBatch select_demos(const Demonstrations& demos, uint64_t max_steps,
                       uint64_t seed, int options, bool check_labels,
                       const ControlLimits& limits) {
  if (demos.episodes.empty()) {
    throw std::invalid_argument(
        "no demonstrations: at least one episode is needed");
  }
  for (const DemoEpisode& e : demos.episodes) {
    if (e.length() == 0) {
      throw std::invalid_argument("demonstration episode '" + e.source +
                                  "' has no step; every episode needs at "
                                  "least one (observation, action) pair");
    }
  }
  std::vector<size_t> order(demos.episodes.size());
  std::iota(order.begin(), order.end(), 0);
  Rng rng(seed);
  for (size_t i = order.size(); i > 1; --i) {
    std::swap(order[i - 1], order[rng.next_u64() % i]);
  }
  std::vector<const DemoEpisode*> chosen;
  int64_t steps = 0;
  for (size_t i : order) {
    if (max_steps > 0 && static_cast<uint64_t>(steps) >= max_steps) break;
    chosen.push_back(&demos.episodes[i]);
    steps += demos.episodes[i].length();
  }
  DemoBatch batch;
  const bool annotated = options > 0 && demos.annotated();
  batch.observations = torch::empty({steps, demos.observation_size});
  batch.actions = torch::empty({steps, demos.action_size});
  torch::Tensor labels;
  if (annotated) labels = torch::empty({steps}, torch::kLong);
  double total_return = 0;
  bool has_rewards = true;
  int64_t row = 0;
  for (const DemoEpisode* e : chosen) {
    const int64_t length = e->length();
    batch.segments.starts.push_back(row);
    batch.segments.lengths.push_back(length);
    batch.observations.narrow(0, row, length)
        .copy_(torch::from_blob(const_cast<double*>(e->observations.data()),
                                {length, demos.observation_size},
                                torch::kDouble));
    batch.actions.narrow(0, row, length)
        .copy_(torch::from_blob(const_cast<double*>(e->actions.data()),
                                {length, demos.action_size}, torch::kDouble));
    if (annotated) {
      for (int64_t t = 0; t < length; ++t) {
        if (e->options[t] < 0 || e->options[t] >= options) {
          throw std::invalid_argument(
              e->source + " has option label " + std::to_string(e->options[t]) +
              " at step " + std::to_string(t) + "; the policy has options 0.." +
              std::to_string(options - 1));
        }
        labels[row + t] = e->options[t];
      }
    }
    has_rewards &= e->rewards.size() == length;
    total_return += e->total_reward();
    batch.episode_terminated.push_back(e->terminated);
    row += length;
  }
  if (annotated) (check_labels ? batch.true_labels : batch.labels) = labels;
  if (has_rewards) batch.mean_return = total_return / chosen.size();
  if (!batch.observations.isfinite().all().item<bool>() ||
      !batch.actions.isfinite().all().item<bool>()) {
    throw std::invalid_argument(
        "the demonstrations hold a non-finite observation or action");
  }
  batch.actions = limits.clip(batch.actions);
  return batch;
}

void DemoBatch::save(torch::serialize::OutputArchive& archive) const {
  const auto or_empty = [](const torch::Tensor& t) {
    return t.defined() ? t : torch::empty({0}, torch::kLong);
  };
  archive.write("demo_observations", observations);
  archive.write("demo_actions", actions);
  archive.write("demo_labels", or_empty(labels));
  archive.write("demo_true_labels", or_empty(true_labels));
  archive.write("demo_starts", torch::tensor(segments.starts));
  archive.write("demo_lengths", torch::tensor(segments.lengths));
  archive.write("demo_terminated",
                torch::tensor(std::vector<uint8_t>(episode_terminated.begin(),
                                                   episode_terminated.end())));
}

void DemoBatch::load(torch::serialize::InputArchive& archive) {
  torch::Tensor read_labels, starts, lengths;
  archive.read("demo_observations", observations);
  archive.read("demo_actions", actions);
  archive.read("demo_labels", read_labels);
  archive.read("demo_starts", starts);
  archive.read("demo_lengths", lengths);
  if (read_labels.numel() > 0) labels = read_labels;
  torch::Tensor read_true_labels;
  if (archive.try_read("demo_true_labels", read_true_labels) &&
      read_true_labels.numel() > 0) {
    true_labels = read_true_labels;
  }
  segments = Segments();
  for (int64_t i = 0; i < starts.numel(); ++i) {
    segments.starts.push_back(starts[i].item<int64_t>());
    segments.lengths.push_back(lengths[i].item<int64_t>());
  }
  episode_terminated.clear();
  torch::Tensor terminated;
  if (archive.try_read("demo_terminated", terminated)) {
    for (int64_t i = 0; i < terminated.numel(); ++i) {
      episode_terminated.push_back(terminated[i].item<uint8_t>() != 0);
    }
    return;
  }
  // A state saved before the flags: its count, which tells which only when
  // none or all of the episodes terminated.
  torch::Tensor count;
  archive.read("demo_terminations", count);
  const int64_t terminations = count.item<int64_t>();
  if (terminations != 0 && terminations != starts.numel()) {
    throw std::runtime_error(
        "the state's demos say " + std::to_string(terminations) + " of " +
        std::to_string(starts.numel()) +
        " episodes terminated but not which (a state saved before the "
        "per-episode flags); start the run afresh");
  }
  episode_terminated.assign(starts.numel(), terminations != 0);
}

int64_t DemoBatch::terminations() const {
  return std::count(episode_terminated.begin(), episode_terminated.end(), true);
}

}  // namespace hairl
