// Reward checkpoints (reward.pt): a run's learned reward as a product of its
// own, beside its policy.pt.
//
// A checked file (io/checked_file.h) of kind "reward" whose payload, a
// LibTorch archive, holds the task, the observation and action sizes, the
// options the reward is defined over (0: a flat f(S, A)), the algo that
// learned it, what a step's reward makes of f, whether the absorbing state's
// reward was learned, the discriminator's configuration (YAML) and weights,
// the observation normaliser f was trained behind, and the environment steps
// trained. Loading checks all of it.
#pragma once

#include <cstdint>
#include <string>

#include "hairl/core/config.h"
#include "hairl/io/checked_file.h"
#include "hairl/nn/discriminator.h"
#include "hairl/nn/policy.h"

namespace hairl {

constexpr uint32_t kRewardCheckpointVersion = 1;

// A step's reward from the discriminator's f: the reward the run's policy
// was paid with the policy's own term (AIRL's -tau log pi) left out, since
// another policy's is another. f itself (AIRL's disentangled reward, from
// airl_reward logit or f), sigmoid(f) (D's, from airl_reward d: positive,
// so that staying alive pays), or softplus(f) = -log(1 - D) (GAIL's, and
// AIRL's airl_reward softplus).
enum class RewardForm { kF, kSigmoid, kSoftplus };
const EnumNames<RewardForm>& enum_names(RewardForm);

struct RewardCheckpoint {
  std::string task;
  std::string algo;  // the run's algo that learned it
  RewardForm form = RewardForm::kF;
  int observation_size = 0;
  int action_size = 0;
  bool absorbing = false;  // the absorbing state's reward was learned
  uint64_t training_steps = 0;
  Discriminator discriminator{nullptr};  // options() = 0: flat
  ObservationNormalizer normalizer;

  int options() const { return discriminator->options(); }
};

// Throws CheckpointError when the file cannot be written; an existing file
// at `path` is then left as it was.
void save_reward(const std::string& path, const RewardCheckpoint& reward);
std::string reward_checkpoint_bytes(const RewardCheckpoint& reward);

// Throws CheckpointError for a missing, truncated or corrupt file, a file
// that is not a hairl reward, an unknown version, or weights that do not fit
// the stored configuration; `name` says where bytes came from in messages.
RewardCheckpoint load_reward(const std::string& path);
RewardCheckpoint reward_from_checkpoint_bytes(const std::string& bytes,
                                              const std::string& name);

}  // namespace hairl
