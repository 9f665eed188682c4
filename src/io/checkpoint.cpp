#include "hairl/io/checkpoint.h"

#include <torch/torch.h>

#include <sstream>

#include "archive_values.h"
#include "hairl/core/config.h"
#include "hairl/core/text.h"
#include "hairl/sim/task.h"

namespace hairl {

namespace {
constexpr const char* kKind = "policy";
constexpr const char* kWhat = "policy checkpoint";

PolicyCheckpoint read_checkpoint(const std::string& data,
                                 const std::string& path) {
  const std::string payload =
      checked_payload(data, path, kKind, kPolicyCheckpointVersion);
  torch::serialize::InputArchive archive;
  archive.load_from(payload.data(), payload.size());
  PolicyCheckpoint checkpoint;
  checkpoint.task = read_value<std::string>(archive, path, "task", kWhat);
  const int64_t observation_size =
      read_value<int64_t>(archive, path, "observation_size", kWhat);
  const int64_t action_size =
      read_value<int64_t>(archive, path, "action_size", kWhat);
  checkpoint.training_steps = static_cast<uint64_t>(
      read_value<int64_t>(archive, path, "training_steps", kWhat));
  PolicyConfig config;
  try {
    read_config(Config::from_string(read_value<std::string>(
                                        archive, path, "policy_config", kWhat),
                                    path + ": policy_config"),
                config);
    checkpoint.policy = make_policy(static_cast<int>(observation_size),
                                    static_cast<int>(action_size), config);
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(
        "checkpoint '" + path +
        "' has an invalid network configuration: " + e.what());
  }
  load_module(archive, path, "policy", *checkpoint.policy);
  checkpoint.policy->eval();
  return checkpoint;
}
}  // namespace

std::string policy_checkpoint_bytes(const std::string& task, PolicyImpl& policy,
                                    uint64_t training_steps) {
  torch::serialize::OutputArchive archive;
  archive.write("task", c10::IValue(task));
  archive.write("observation_size",
                c10::IValue(static_cast<int64_t>(policy.observation_size())));
  archive.write("action_size",
                c10::IValue(static_cast<int64_t>(policy.action_size())));
  archive.write("policy_config", c10::IValue(config_to_yaml(policy.config())));
  archive.write("training_steps",
                c10::IValue(static_cast<int64_t>(training_steps)));
  torch::serialize::OutputArchive weights;
  policy.save(weights);
  archive.write("policy", weights);
  std::ostringstream payload;
  archive.save_to(payload);
  return checked_bytes(kKind, kPolicyCheckpointVersion, payload.str());
}

void save_policy(const std::string& path, const std::string& task,
                 PolicyImpl& policy, uint64_t training_steps) {
  write_file_atomically(path,
                        policy_checkpoint_bytes(task, policy, training_steps));
}

PolicyCheckpoint policy_from_checkpoint_bytes(const std::string& bytes,
                                              const std::string& name) {
  try {
    return read_checkpoint(bytes, name);
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    // LibTorch's readers throw several kinds of errors on damaged archives.
    throw CheckpointError("checkpoint '" + name + "' is damaged (" +
                          first_line(e.what()) + ")");
  }
}

PolicyCheckpoint load_policy(const std::string& path) {
  return policy_from_checkpoint_bytes(read_checkpoint_file(path, kKind), path);
}

void check_compatible(const PolicyCheckpoint& checkpoint,
                      const std::string& path, const std::string& task,
                      int observation_size, int action_size) {
  const PolicyImpl& p = *checkpoint.policy;
  if (!same_base_task(checkpoint.task, task) ||
      p.observation_size() != observation_size ||
      p.action_size() != action_size) {
    throw CheckpointError("checkpoint '" + path + "' is for " +
                          task_with_sizes(checkpoint.task, p.observation_size(),
                                          p.action_size()) +
                          "; expected " +
                          task_with_sizes(task, observation_size, action_size));
  }
}

}  // namespace hairl
