#include "hairl/rl/collector.h"

#include <torch/torch.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "hairl/io/checkpoint.h"

namespace hairl {

namespace {
// The number of slices; throws for fewer than one environment or one
// environment per slice.
int slice_count(int envs, int slice_envs) {
  if (envs < 1 || slice_envs < 1) {
    throw std::invalid_argument(
        "a collector needs at least 1 environment and 1 environment per "
        "slice; got " +
        std::to_string(envs) + " and " + std::to_string(slice_envs));
  }
  return (envs + slice_envs - 1) / slice_envs;
}
}  // namespace

Collector::Collector(ModelPtr model, std::shared_ptr<const Task> task, int envs,
                     int slice_envs, uint64_t seed, int threads)
    : task_name_(task->name()),
      envs_(envs),
      pool_(std::max(1, std::min(threads, slice_count(envs, slice_envs)))) {
  for (int first = 0; first < envs; first += slice_envs) {
    slices_.push_back(std::make_unique<RolloutSlice>(
        model, task, first, std::min(slice_envs, envs - first), seed));
  }
}

Rollout Collector::collect(PolicyImpl& policy, int steps,
                           bool update_normalizer, bool clip_actions,
                           int argmax_option_envs) {
  if (argmax_option_envs < 0 || argmax_option_envs > envs_) {
    throw std::invalid_argument(
        "argmax_option_envs is " + std::to_string(argmax_option_envs) +
        "; expected 0 to the " + std::to_string(envs_) + " environments");
  }
  // Set once, here: the slices' threads must not write the module's flags.
  const EvalMode eval_mode(policy);
  std::vector<int> local;
  std::vector<SliceRollout> parts =
      dispatch(policy, steps, clip_actions, argmax_option_envs, &local);
  pool_.parallel_for(static_cast<int>(local.size()), [&](int k) {
    RolloutSlice& slice = *slices_[local[k]];
    parts[local[k]] = slice.collect(policy, steps, clip_actions,
                                    argmax_envs(slice, argmax_option_envs));
  });
  SliceRollout all = join_slices(parts);
  if (update_normalizer) policy.update_normalizer(all.rollout.raw_observations);
  return std::move(all.rollout);
}

int Collector::argmax_envs(const RolloutSlice& slice,
                           int argmax_option_envs) const {
  return std::clamp(argmax_option_envs - slice.first_env(), 0, slice.envs());
}

std::vector<SliceRollout> Collector::dispatch(PolicyImpl& policy, int steps,
                                              bool clip_actions,
                                              int argmax_option_envs,
                                              std::vector<int>* local) {
  std::vector<SliceRollout> parts(slices_.size());
  if (dispatcher_ == nullptr || !dispatcher_->has_workers()) {
    for (int i = 0; i < slices(); ++i) local->push_back(i);
    return parts;
  }
  const std::string policy_bytes =
      policy_checkpoint_bytes(task_name_, policy, 0);
  std::vector<SliceJob> jobs;
  for (const auto& slice : slices_) {
    SliceJob job;
    job.task = task_name_;
    job.first_env = slice->first_env();
    job.envs = slice->envs();
    job.steps = steps;
    job.clip_actions = clip_actions;
    job.argmax_envs = argmax_envs(*slice, argmax_option_envs);
    job.slice_state = slice_state_bytes(*slice);
    job.policy = policy_bytes;
    jobs.push_back(std::move(job));
  }
  const std::vector<std::optional<SliceJobResult>> results =
      dispatcher_->run(jobs);
  for (int i = 0; i < slices(); ++i) {
    if (i < static_cast<int>(results.size()) && results[i]) {
      try {
        SliceRollout part = decode_slice_rollout(results[i]->rollout);
        if (part.rollout.steps != steps ||
            part.rollout.envs != slices_[i]->envs()) {
          throw std::invalid_argument("a slice's rollout of another shape");
        }
        load_slice_state(*slices_[i], results[i]->slice_state);
        parts[i] = std::move(part);
        continue;
      } catch (const std::invalid_argument&) {
        // A damaged result: the slice as it was, run here.
        load_slice_state(*slices_[i], jobs[i].slice_state);
      }
    }
    local->push_back(i);
  }
  return parts;
}

void Collector::save(torch::serialize::OutputArchive& archive) const {
  archive.write("slice_envs",
                torch::tensor(static_cast<int64_t>(slices_.front()->envs())));
  archive.write("envs", torch::tensor(static_cast<int64_t>(envs_)));
  for (const auto& slice : slices_) slice->save(archive);
}

void Collector::load(torch::serialize::InputArchive& archive) {
  torch::Tensor slice_envs, envs;
  archive.read("slice_envs", slice_envs);
  archive.read("envs", envs);
  if (envs.item<int64_t>() != envs_ ||
      slice_envs.item<int64_t>() != slices_.front()->envs()) {
    throw std::invalid_argument(
        "collector state is for " + std::to_string(envs.item<int64_t>()) +
        " environments in slices of " +
        std::to_string(slice_envs.item<int64_t>()) + "; expected " +
        std::to_string(envs_) + " in slices of " +
        std::to_string(slices_.front()->envs()));
  }
  // Slice by slice: a damaged slice after the first leaves the first loaded,
  // which the caller discards with the whole state.
  for (const auto& slice : slices_) slice->load(archive);
}

}  // namespace hairl
