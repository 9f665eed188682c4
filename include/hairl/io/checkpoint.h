// Policy checkpoints: one versioned file format for every policy kind.
//
// A checkpoint is a checked file (magic, version, length, checksum) whose
// payload, a LibTorch archive, holds the task, the observation and action
// sizes, the network configuration (as YAML), the weights, the observation
// normaliser and the number of environment steps trained. Loading checks all
// of it.
#pragma once

#include <cstdint>
#include <string>

#include "hairl/io/checked_file.h"
#include "hairl/nn/policy.h"

namespace hairl {

constexpr uint32_t kPolicyCheckpointVersion = 1;

struct PolicyCheckpoint {
  std::string task;
  uint64_t training_steps = 0;
  Policy policy;
};

// Throws CheckpointError when the file cannot be written; an existing file
// at `path` is then left as it was.
void save_policy(const std::string& path, const std::string& task,
                 PolicyImpl& policy, uint64_t training_steps);

// Throws CheckpointError for a missing, truncated or corrupt file, a file
// that is not a hairl policy, an unknown version, or weights that do not fit
// the stored configuration.
PolicyCheckpoint load_policy(const std::string& path);

// A checkpoint as bytes (what save_policy writes), for a policy sent to
// another process (rollout workers), and back; `name` says where the bytes
// came from in messages. The same checks and errors as load_policy.
std::string policy_checkpoint_bytes(const std::string& task, PolicyImpl& policy,
                                    uint64_t training_steps);
PolicyCheckpoint policy_from_checkpoint_bytes(const std::string& bytes,
                                              const std::string& name);

// Throws CheckpointError unless the checkpoint is for `task` (or a task of
// the same base: a hopper policy runs in hopper_heavy_torso) with these
// sizes.
void check_compatible(const PolicyCheckpoint& checkpoint,
                      const std::string& path, const std::string& task,
                      int observation_size, int action_size);

}  // namespace hairl
