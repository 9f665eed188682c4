#include "hairl/il/discriminator_replay.h"

#include <torch/torch.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hairl/rl/rollout.h"

namespace hairl {

namespace {

// The samples' tensors by name, for whatever walks all of them.
struct ReplayTensor {
  const char* name;
  torch::Tensor ReplaySamples::*field;
};
constexpr ReplayTensor kReplayTensors[] = {
    {"raw_observations", &ReplaySamples::raw_observations},
    {"raw_successors", &ReplaySamples::raw_successors},
    {"ended", &ReplaySamples::ended},
    {"prev_options", &ReplaySamples::prev_options},
    {"options", &ReplaySamples::options},
    {"actions", &ReplaySamples::actions},
    {"executed", &ReplaySamples::executed}};

}  // namespace

ReplaySamples ReplaySamples::select(const torch::Tensor& index) const {
  ReplaySamples out;
  for (const ReplayTensor& t : kReplayTensors) {
    out.*t.field = (this->*t.field).index_select(0, index);
  }
  return out;
}

DiscriminatorReplay::DiscriminatorReplay(int64_t capacity, int observation_size,
                                         int action_size)
    : capacity_(capacity) {
  if (capacity < 1) {
    throw std::invalid_argument("a replay of " + std::to_string(capacity) +
                                " samples; expected at least 1");
  }
  kept_.raw_observations = torch::zeros({0, observation_size});
  kept_.raw_successors = torch::zeros({0, observation_size});
  kept_.ended = torch::zeros({0}, torch::kBool);
  kept_.prev_options = torch::zeros({0}, torch::kLong);
  kept_.options = torch::zeros({0}, torch::kLong);
  kept_.actions = torch::zeros({0, action_size});
  kept_.executed = torch::zeros({0, action_size});
}

ReplaySamples DiscriminatorReplay::draw(int64_t rows,
                                        at::Generator& generator) const {
  const int64_t take = std::min(rows, size());
  if (take == 0) return kept_;
  return kept_.select(
      torch::randperm(size(), generator, torch::kLong).narrow(0, 0, take));
}

void DiscriminatorReplay::offer(const Rollout& rollout,
                                const torch::Tensor& executed,
                                at::Generator& generator) {
  // Row t * B + b's successor is row (t + 1) * B + b, unless the time limit
  // cut the episode there (its final state is kept normalised only).
  const int64_t known = static_cast<int64_t>(rollout.steps - 1) * rollout.envs;
  if (known <= 0) return;
  const torch::Tensor candidates =
      rollout.truncated.narrow(0, 0, known).logical_not().nonzero().squeeze(1);
  const int64_t count = candidates.size(0);
  ReplaySamples candidate;
  candidate.raw_observations =
      rollout.raw_observations.index_select(0, candidates);
  candidate.raw_successors =
      rollout.raw_observations.index_select(0, candidates + rollout.envs);
  candidate.ended = rollout.terminated.index_select(0, candidates);
  candidate.prev_options = rollout.prev_options.index_select(0, candidates);
  candidate.options = rollout.options.index_select(0, candidates);
  candidate.actions = rollout.actions.index_select(0, candidates);
  candidate.executed = executed.index_select(0, candidates);

  // Reservoir sampling: the n-th step offered takes a uniformly drawn slot
  // when that draw falls among the capacity's, so every step offered so far
  // is kept with the same probability.
  const torch::Tensor draws =
      torch::rand({count}, generator, torch::TensorOptions(torch::kDouble));
  const double* u = draws.data_ptr<double>();
  const int64_t old_size = size();
  int64_t new_size = old_size;
  std::vector<int64_t> source(std::min(capacity_, old_size + count), -1);
  for (int64_t k = 0; k < count; ++k) {
    ++offered_;
    if (new_size < capacity_) {
      source[new_size++] = k;
      continue;
    }
    const auto slot =
        static_cast<int64_t>(u[k] * static_cast<double>(offered_));
    if (slot < capacity_) source[slot] = k;
  }
  std::vector<int64_t> slots, from;
  for (int64_t slot = 0; slot < new_size; ++slot) {
    if (source[slot] >= 0) {
      slots.push_back(slot);
      from.push_back(source[slot]);
    }
  }
  if (slots.empty()) return;
  const torch::Tensor slot_index = torch::tensor(slots, torch::kLong);
  const torch::Tensor from_index = torch::tensor(from, torch::kLong);
  for (const ReplayTensor& t : kReplayTensors) {
    torch::Tensor& kept = kept_.*t.field;
    if (new_size > old_size) {
      std::vector<int64_t> shape = kept.sizes().vec();
      shape[0] = new_size - old_size;
      kept = torch::cat({kept, torch::zeros(shape, kept.options())});
    }
    kept.index_copy_(0, slot_index,
                     (candidate.*t.field).index_select(0, from_index));
  }
}

void DiscriminatorReplay::save(torch::serialize::OutputArchive& archive) const {
  for (const ReplayTensor& t : kReplayTensors) {
    archive.write(std::string("replay_") + t.name, kept_.*t.field);
  }
  archive.write("replay_offered", torch::tensor({offered_}, torch::kLong));
}

void DiscriminatorReplay::load(torch::serialize::InputArchive& archive) {
  const auto refuse = [](const std::string& what) {
    throw std::runtime_error("the run's discriminator replay " + what);
  };
  const auto read = [&](const std::string& name) {
    torch::Tensor tensor;
    if (!archive.try_read("replay_" + name, tensor)) {
      refuse("has no " + name +
             " (a state saved with discriminator_replay 0?)");
    }
    return tensor;
  };
  ReplaySamples loaded;
  for (const ReplayTensor& t : kReplayTensors) {
    const torch::Tensor tensor = read(t.name);
    const torch::Tensor& mine = kept_.*t.field;
    std::vector<int64_t> expected = mine.sizes().vec();
    expected[0] = tensor.dim() > 0 ? tensor.size(0) : 0;
    if (tensor.scalar_type() != mine.scalar_type() ||
        tensor.sizes().vec() != expected) {
      std::ostringstream message;
      message << t.name << " are " << tensor.scalar_type() << " "
              << tensor.sizes() << "; expected " << mine.scalar_type() << ", "
              << (mine.dim() == 2 ? mine.size(1) : 1) << " a row";
      refuse(message.str());
    }
    loaded.*t.field = tensor;
  }
  const int64_t rows = loaded.rows();
  for (const ReplayTensor& t : kReplayTensors) {
    if ((loaded.*t.field).size(0) != rows) {
      refuse(std::string("has ") + std::to_string((loaded.*t.field).size(0)) +
             " " + t.name + " for " + std::to_string(rows) + " observations");
    }
  }
  const torch::Tensor offered = read("offered");
  if (offered.numel() != 1 || offered.scalar_type() != torch::kLong) {
    refuse("offered count is not one integer");
  }
  const int64_t count = offered.item<int64_t>();
  // A reservoir holds every step offered until it is full, then stays full.
  if (rows != std::min(count, capacity_)) {
    refuse("holds " + std::to_string(rows) + " samples of " +
           std::to_string(count) + " offered; expected min(offered, " +
           std::to_string(capacity_) + ", the capacity)");
  }
  kept_ = loaded;
  offered_ = count;
}

}  // namespace hairl
