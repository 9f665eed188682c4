#include "hairl/nn/antpush_expert.h"

#include <torch/torch.h>

#include <stdexcept>

#include "hairl/sim/task.h"

namespace hairl {

namespace {
constexpr int kAntPushObservations = 107, kAntActions = 8;
// The fixed normaliser's scale: raw / 1000 stays far inside the clip at 10.
constexpr double kRawScale = 1000.0;
// An impossible option's logit: zero probability in float, finite log.
constexpr float kExcluded = -1e4f;

PolicyConfig skill_config(PolicyConfig config) {
  config.kind = PolicyKind::kFlat;
  config.options = 1;
  return config;
}
}  // namespace

PolicyConfig antpush_expert_config(const PolicyConfig& skill_config) {
  PolicyConfig config = skill_config;
  config.kind = PolicyKind::kAntPushExpert;
  config.options = kAntPushStages;
  return config;
}

AntPushExpertImpl::AntPushExpertImpl(int observation_size, int action_size,
                                     const PolicyConfig& config)
    : PolicyImpl(observation_size, action_size, config) {
  if (observation_size != kAntPushObservations || action_size != kAntActions ||
      config.options != kAntPushStages) {
    throw std::invalid_argument(
        "the antpush expert needs AntPush's 107 observations, 8 actions and " +
        std::to_string(kAntPushStages) + " options; got " +
        std::to_string(observation_size) + ", " + std::to_string(action_size) +
        " and " + std::to_string(config.options));
  }
  skill_ = register_module(
      "skill", std::make_shared<FlatPolicyImpl>(kAntGoalFeatures, kAntActions,
                                                skill_config(config)));
  torch::NoGradGuard no_grad;
  named_buffers(/*recurse=*/false)["obs_var"].fill_(kRawScale * kRawScale);
}

void AntPushExpertImpl::set_skill(PolicyImpl& skill) {
  if (skill.config().kind != PolicyKind::kFlat ||
      skill.observation_size() != kAntGoalFeatures ||
      skill.action_size() != kAntActions) {
    throw std::invalid_argument(
        "the antpush expert's skill must be a flat antgoal policy (" +
        std::to_string(kAntGoalFeatures) +
        " observations, 8 actions); got "
        "a " +
        enum_name(skill.config().kind) + " policy of " +
        std::to_string(skill.observation_size()) + " and " +
        std::to_string(skill.action_size()));
  }
  torch::NoGradGuard no_grad;
  auto ours = skill_->named_parameters();
  auto theirs = skill.named_parameters();
  auto our_buffers = skill_->named_buffers();
  auto their_buffers = skill.named_buffers();
  if (ours.size() != theirs.size() ||
      our_buffers.size() != their_buffers.size()) {
    throw std::invalid_argument(
        "the skill's network does not have this expert's shape");
  }
  for (const auto& item : theirs) {
    torch::Tensor* mine = ours.find(item.key());
    if (mine == nullptr || !mine->sizes().equals(item.value().sizes())) {
      throw std::invalid_argument("the skill's " + item.key() +
                                  " does not fit this expert's network");
    }
    mine->copy_(item.value());
  }
  for (const auto& item : their_buffers) {
    torch::Tensor* mine = our_buffers.find(item.key());
    if (mine == nullptr) {
      throw std::invalid_argument("the skill's " + item.key() +
                                  " has no place in this expert");
    }
    mine->copy_(item.value());
  }
}

torch::Tensor AntPushExpertImpl::raw_observations(
    const torch::Tensor& normalized) const {
  // The inverse of the fixed normaliser (mean 0, scale kRawScale).
  return (normalized.to(torch::kDouble) * kRawScale).contiguous();
}

torch::Tensor AntPushExpertImpl::option_logits(
    const torch::Tensor& normalized, const torch::Tensor& prev_option) {
  const torch::Tensor raw = raw_observations(normalized);
  const torch::Tensor previous = prev_option.to(torch::kLong).contiguous();
  const int64_t rows = raw.size(0);
  torch::Tensor logits = torch::full({rows, kAntPushStages}, kExcluded);
  const double* obs = raw.data_ptr<double>();
  const int64_t* prev = previous.data_ptr<int64_t>();
  float* out = logits.data_ptr<float>();
  for (int64_t b = 0; b < rows; ++b) {
    const int stage = antpush_stage(obs + b * kAntPushObservations,
                                    static_cast<int>(prev[b]));
    out[b * kAntPushStages + stage] = 0.0f;
  }
  return logits;
}

GaussianParams AntPushExpertImpl::action_distribution(
    const torch::Tensor& normalized, const torch::Tensor& option) {
  const torch::Tensor raw = raw_observations(normalized);
  const torch::Tensor stages = option.to(torch::kLong).contiguous();
  const int64_t rows = raw.size(0);
  torch::Tensor features =
      torch::empty({rows, kAntGoalFeatures}, torch::kDouble);
  const double* obs = raw.data_ptr<double>();
  const int64_t* stage = stages.data_ptr<int64_t>();
  double* out = features.data_ptr<double>();
  for (int64_t b = 0; b < rows; ++b) {
    const double* row = obs + b * kAntPushObservations;
    double waypoint[2];
    antpush_waypoint(static_cast<int>(stage[b]), row, waypoint);
    // AntPush observations start with qpos[0:15] and qvel[0:14].
    ant_goal_features(row, row + 15, waypoint, out + b * kAntGoalFeatures);
  }
  const torch::Tensor none = torch::zeros({rows}, torch::kLong);
  return skill_->action_distribution(skill_->normalize(features), none);
}

torch::Tensor AntPushExpertImpl::option_values(
    const torch::Tensor& normalized) {
  return torch::zeros({normalized.size(0), kAntPushStages});
}

std::vector<torch::Tensor> AntPushExpertImpl::low_level_parameters() {
  return skill_->low_level_parameters();
}

std::vector<torch::Tensor> AntPushExpertImpl::critic_parameters() {
  return skill_->critic_parameters();
}

}  // namespace hairl
