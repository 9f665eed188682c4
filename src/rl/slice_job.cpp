#include "hairl/rl/slice_job.h"

#include <torch/torch.h>

#include <sstream>
#include <stdexcept>

#include "hairl/core/text.h"
#include "hairl/io/checkpoint.h"
#include "hairl/sim/task.h"

namespace hairl {

namespace {
std::string archive_bytes(torch::serialize::OutputArchive& archive) {
  std::ostringstream out;
  archive.save_to(out);
  return out.str();
}

torch::Tensor ints(const std::vector<int>& v) {
  return torch::tensor(std::vector<int64_t>(v.begin(), v.end()));
}

std::vector<int> to_ints(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kLong).contiguous();
  return std::vector<int>(c.data_ptr<int64_t>(),
                          c.data_ptr<int64_t>() + c.numel());
}

}  // namespace

std::string slice_state_bytes(const RolloutSlice& slice) {
  torch::serialize::OutputArchive archive;
  slice.save(archive);
  return archive_bytes(archive);
}

void load_slice_state(RolloutSlice& slice, const std::string& bytes) {
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(bytes.data(), bytes.size());
    slice.load(archive);
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    throw std::invalid_argument("the state of the slice from environment " +
                                std::to_string(slice.first_env()) +
                                " is damaged or not for it (" +
                                first_line(e.what()) + ")");
  }
}

std::string encode_slice_rollout(const SliceRollout& s) {
  const Rollout& r = s.rollout;
  torch::serialize::OutputArchive archive;
  archive.write("shape", ints({r.steps, r.envs}));
  for (const RolloutTensor& t : rollout_tensors()) {
    archive.write(t.name, r.*t.field);
  }
  archive.write(
      "episode_returns",
      torch::from_blob(const_cast<double*>(r.episode_returns.data()),
                       {static_cast<int64_t>(r.episode_returns.size())},
                       torch::kDouble)
          .clone());
  archive.write("episode_lengths", ints(r.episode_lengths));
  archive.write("episode_end_step", ints(s.episode_end_step));
  archive.write("episode_env", ints(s.episode_env));
  return archive_bytes(archive);
}

SliceRollout decode_slice_rollout(const std::string& bytes) {
  SliceRollout s;
  Rollout& r = s.rollout;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(bytes.data(), bytes.size());
    torch::Tensor shape, returns, lengths, end_step, env;
    archive.read("shape", shape);
    const std::vector<int> dims = to_ints(shape);
    if (dims.size() != 2) throw std::invalid_argument("no shape");
    r.steps = dims[0];
    r.envs = dims[1];
    for (const RolloutTensor& t : rollout_tensors()) {
      archive.read(t.name, r.*t.field);
    }
    archive.read("episode_returns", returns);
    archive.read("episode_lengths", lengths);
    archive.read("episode_end_step", end_step);
    archive.read("episode_env", env);
    returns = returns.to(torch::kDouble).contiguous();
    r.episode_returns.assign(returns.data_ptr<double>(),
                             returns.data_ptr<double>() + returns.numel());
    r.episode_lengths = to_ints(lengths);
    s.episode_end_step = to_ints(end_step);
    s.episode_env = to_ints(env);
  } catch (const std::exception& e) {
    throw std::invalid_argument("a slice's rollout is damaged (" +
                                first_line(e.what()) + ")");
  }
  const int64_t rows = static_cast<int64_t>(r.steps) * r.envs;
  for (const RolloutTensor& t : rollout_tensors()) {
    const torch::Tensor& tensor = r.*t.field;
    if (tensor.dim() < 1 || tensor.size(0) != (t.per_step ? rows : r.envs)) {
      throw std::invalid_argument(std::string("a slice's rollout has ") +
                                  t.name + " of the wrong size");
    }
  }
  if (r.episode_lengths.size() != r.episode_returns.size() ||
      s.episode_end_step.size() != r.episode_returns.size() ||
      s.episode_env.size() != r.episode_returns.size()) {
    throw std::invalid_argument(
        "a slice's rollout lists its episodes unevenly");
  }
  return s;
}

struct SliceWorker::TaskModel {
  std::shared_ptr<const Task> task;
  ModelPtr model;
  int observation_size, action_size;
};

SliceWorker::SliceWorker(std::string model_dir)
    : model_dir_(std::move(model_dir)) {}

const SliceWorker::TaskModel& SliceWorker::task_model(const std::string& name) {
  auto found = models_.find(name);
  if (found != models_.end()) return *found->second;
  auto tm = std::make_shared<TaskModel>();
  tm->task = make_task(name);
  tm->model = load_model(model_dir_ + "/" + tm->task->model_file());
  const Env probe(tm->model, tm->task, 0);
  tm->observation_size = probe.observation_size();
  tm->action_size = probe.action_size();
  return *models_.emplace(name, tm).first->second;
}

SliceJobResult SliceWorker::run(const SliceJob& job) {
  if (job.version != kSliceJobVersion) {
    throw std::invalid_argument(
        "a rollout job of format version " + std::to_string(job.version) +
        "; this worker reads version " + std::to_string(kSliceJobVersion) +
        " (run the same hairl on the trainer and every worker)");
  }
  if (job.envs < 1 || job.first_env < 0 || job.steps < 1 ||
      job.argmax_envs < 0 || job.argmax_envs > job.envs) {
    throw std::invalid_argument(
        "a rollout job of " + std::to_string(job.envs) + " environments from " +
        std::to_string(job.first_env) + ", " + std::to_string(job.steps) +
        " steps, " + std::to_string(job.argmax_envs) +
        " on the argmax option; expected at least 1 environment and 1 step, "
        "0 to all of them on the argmax option");
  }
  const TaskModel& tm = task_model(job.task);
  const std::string name = "the policy of a " + job.task + " rollout job";
  PolicyCheckpoint checkpoint;
  try {
    checkpoint = policy_from_checkpoint_bytes(job.policy, name);
    check_compatible(checkpoint, name, job.task, tm.observation_size,
                     tm.action_size);
  } catch (const CheckpointError& e) {
    throw std::invalid_argument(e.what());
  }
  RolloutSlice slice(tm.model, tm.task, job.first_env, job.envs, 0);
  load_slice_state(slice, job.slice_state);
  const SliceRollout rollout = slice.collect(*checkpoint.policy, job.steps,
                                             job.clip_actions, job.argmax_envs);
  return {encode_slice_rollout(rollout), slice_state_bytes(slice)};
}

}  // namespace hairl
