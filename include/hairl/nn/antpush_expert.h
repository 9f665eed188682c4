// AntPush's composed expert: a scripted high level over a learned skill.
//
// The high level is AntPush's stage sequence (antpush_stage: walk left,
// walk up, push the block right, walk to the goal), one option per stage;
// every option's low level is the same AntGoal skill (a flat policy trained
// with train_expert on task antgoal) walking to that stage's waypoint. The
// policy acts on raw AntPush observations: its own normaliser is fixed to
// a scale that leaves them unclipped, and the skill's normaliser applies to
// the features it computes. It runs wherever a policy runs (evaluation, the
// policy node, demo recording); it is not trained further.
#pragma once

#include "hairl/nn/flat_policy.h"
#include "hairl/nn/policy.h"

namespace hairl {

class AntPushExpertImpl : public PolicyImpl {
 public:
  // `config` is the skill's (actor_hidden, activation, log_std, ...) with
  // kind "antpush_expert" and options = 4. Throws std::invalid_argument
  // unless the sizes are AntPush's (107 observations, 8 actions).
  AntPushExpertImpl(int observation_size, int action_size,
                    const PolicyConfig& config);

  // Copies a trained AntGoal skill's weights and normaliser in. Throws
  // std::invalid_argument for a policy that is not a flat one of
  // AntGoal's sizes and this policy's network shape.
  void set_skill(PolicyImpl& skill);

  torch::Tensor option_logits(const torch::Tensor& normalized,
                              const torch::Tensor& prev_option) override;
  GaussianParams action_distribution(const torch::Tensor& normalized,
                                     const torch::Tensor& option) override;
  torch::Tensor option_values(const torch::Tensor& normalized) override;

  std::vector<torch::Tensor> high_level_parameters() override { return {}; }
  std::vector<torch::Tensor> low_level_parameters() override;
  std::vector<torch::Tensor> critic_parameters() override;

 private:
  torch::Tensor raw_observations(const torch::Tensor& normalized) const;

  std::shared_ptr<FlatPolicyImpl> skill_;
};

// The PolicyConfig of the composed expert over a skill of `skill_config`.
PolicyConfig antpush_expert_config(const PolicyConfig& skill_config);

}  // namespace hairl
