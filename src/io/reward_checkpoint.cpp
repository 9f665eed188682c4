#include "hairl/io/reward_checkpoint.h"

#include <torch/torch.h>

#include <sstream>

#include "archive_values.h"
#include "hairl/core/text.h"
#include "hairl/sim/task.h"

namespace hairl {

namespace {
constexpr const char* kKind = "reward";
constexpr const char* kWhat = "reward checkpoint";

RewardCheckpoint read_reward(const std::string& data, const std::string& path) {
  const std::string payload =
      checked_payload(data, path, kKind, kRewardCheckpointVersion);
  torch::serialize::InputArchive archive;
  archive.load_from(payload.data(), payload.size());
  RewardCheckpoint reward;
  reward.task = read_value<std::string>(archive, path, "task", kWhat);
  reward.algo = read_value<std::string>(archive, path, "algo", kWhat);
  const std::string form =
      read_value<std::string>(archive, path, "form", kWhat);
  const int64_t observation_size =
      read_value<int64_t>(archive, path, "observation_size", kWhat);
  const int64_t action_size =
      read_value<int64_t>(archive, path, "action_size", kWhat);
  const int64_t options = read_value<int64_t>(archive, path, "options", kWhat);
  reward.absorbing = read_value<bool>(archive, path, "absorbing", kWhat);
  reward.training_steps = static_cast<uint64_t>(
      read_value<int64_t>(archive, path, "training_steps", kWhat));
  if (observation_size < 1 || action_size < 1 || options < 0) {
    throw CheckpointError("checkpoint '" + path + "' has invalid sizes (" +
                          std::to_string(observation_size) + " observations, " +
                          std::to_string(action_size) + " actions, " +
                          std::to_string(options) + " options)");
  }
  try {
    make_task(reward.task);
  } catch (const std::invalid_argument& e) {
    throw CheckpointError("checkpoint '" + path + "' is for " + e.what());
  }
  reward.observation_size = static_cast<int>(observation_size);
  reward.action_size = static_cast<int>(action_size);
  try {
    reward.form = parse_enum<RewardForm>(form, path + ": form");
    DiscriminatorConfig config;
    read_config(
        Config::from_string(read_value<std::string>(
                                archive, path, "discriminator_config", kWhat),
                            path + ": discriminator_config"),
        config);
    reward.discriminator =
        Discriminator(reward.observation_size, reward.action_size,
                      static_cast<int>(options), config);
  } catch (const std::invalid_argument& e) {
    throw CheckpointError("checkpoint '" + path +
                          "' has an invalid configuration: " + e.what());
  }
  load_module(archive, path, "discriminator", *reward.discriminator);
  reward.discriminator->eval();
  reward.normalizer.mean =
      read_tensor(archive, path, "obs_mean", {observation_size});
  reward.normalizer.var =
      read_tensor(archive, path, "obs_var", {observation_size});
  reward.normalizer.count = read_tensor(archive, path, "obs_count", {1});
  if (!torch::isfinite(reward.normalizer.mean).all().item<bool>() ||
      !(reward.normalizer.var >= 0).all().item<bool>() ||
      !torch::isfinite(reward.normalizer.var).all().item<bool>()) {
    throw CheckpointError("checkpoint '" + path +
                          "': its observation normaliser has non-finite "
                          "values or a negative variance");
  }
  return reward;
}
}  // namespace

const EnumNames<RewardForm>& enum_names(RewardForm) {
  static const EnumNames<RewardForm> names = {
      {RewardForm::kF, "f"},
      {RewardForm::kSigmoid, "sigmoid_f"},
      {RewardForm::kSoftplus, "softplus_f"}};
  return names;
}

std::string reward_checkpoint_bytes(const RewardCheckpoint& reward) {
  torch::serialize::OutputArchive archive;
  archive.write("task", c10::IValue(reward.task));
  archive.write("algo", c10::IValue(reward.algo));
  archive.write("form", c10::IValue(std::string(enum_name(reward.form))));
  archive.write("observation_size",
                c10::IValue(static_cast<int64_t>(reward.observation_size)));
  archive.write("action_size",
                c10::IValue(static_cast<int64_t>(reward.action_size)));
  archive.write("options", c10::IValue(static_cast<int64_t>(reward.options())));
  archive.write("absorbing", c10::IValue(reward.absorbing));
  archive.write("training_steps",
                c10::IValue(static_cast<int64_t>(reward.training_steps)));
  archive.write("discriminator_config",
                c10::IValue(config_to_yaml(reward.discriminator->config())));
  torch::serialize::OutputArchive weights;
  reward.discriminator->save(weights);
  archive.write("discriminator", weights);
  archive.write("obs_mean", reward.normalizer.mean);
  archive.write("obs_var", reward.normalizer.var);
  archive.write("obs_count", reward.normalizer.count);
  std::ostringstream payload;
  archive.save_to(payload);
  return checked_bytes(kKind, kRewardCheckpointVersion, payload.str());
}

void save_reward(const std::string& path, const RewardCheckpoint& reward) {
  write_file_atomically(path, reward_checkpoint_bytes(reward));
}

RewardCheckpoint reward_from_checkpoint_bytes(const std::string& bytes,
                                              const std::string& name) {
  try {
    return read_reward(bytes, name);
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    // LibTorch's readers throw several kinds of errors on damaged archives.
    throw CheckpointError("checkpoint '" + name + "' is damaged (" +
                          first_line(e.what()) + ")");
  }
}

RewardCheckpoint load_reward(const std::string& path) {
  return reward_from_checkpoint_bytes(read_checkpoint_file(path, kKind), path);
}

}  // namespace hairl
