// AntPush's composed expert: scripted stages as options over the AntGoal
// skill, its checkpoint, and its refusals.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include "../test_helpers.h"
#include "hairl/io/checkpoint.h"
#include "hairl/nn/antpush_expert.h"
#include "hairl/rl/evaluation.h"
#include "hairl/rl/expert_training.h"
#include "policy_fixtures.h"

namespace hairl {
namespace {

struct Composed {
  Policy skill, expert;
};

Composed compose() {
  torch::manual_seed(3);
  Composed c;
  c.skill = make_policy(kAntGoalFeatures, 8, test::small_flat_policy());
  // A skill normaliser away from the identity, so that copying it matters.
  c.skill->update_normalizer(torch::randn({64, kAntGoalFeatures}) * 2 + 1);
  c.expert =
      make_policy(107, 8, antpush_expert_config(test::small_flat_policy()));
  dynamic_cast<AntPushExpertImpl&>(*c.expert).set_skill(*c.skill);
  return c;
}

// The AntPush observation of the ant at rest at (x, y), the block moved
// `block` metres right of its start.
torch::Tensor observation_at(double x, double y, double block = 0.0) {
  test::TaskFixture f = test::load_task("antpush");
  mjData* data = mj_makeData(f.model.get());
  data->qpos[0] = x;
  data->qpos[1] = y;
  data->qpos[15] = block;
  mj_forward(f.model.get(), data);
  torch::Tensor obs = torch::empty({1, 107}, torch::kDouble);
  f.task->observe(*f.model, *data, obs.data_ptr<double>());
  mj_deleteData(data);
  return obs;
}

TEST(AntPushExpert, OptionsAreTheScriptedStages) {
  Composed c = compose();
  const torch::Tensor obs = torch::cat(
      {observation_at(0, 0), observation_at(-8, 0), observation_at(-8, 8),
       observation_at(-2, 8, 4.0), observation_at(1, 9)});
  const int none = c.expert->initial_option();
  const torch::Tensor prev = torch::tensor({none, none, none, none, 3});
  const PolicyAction a =
      act(*c.expert, c.expert->normalize(obs), prev, ActMode::kDeterministic);
  EXPECT_TRUE(a.option.equal(torch::tensor({0, 1, 2, 3, 3})));
  EXPECT_TRUE(torch::allclose(a.log_prob_high, torch::zeros({5})));
}

TEST(AntPushExpert, ActionsAreTheSkillsTowardEachStagesWaypoint) {
  Composed c = compose();
  const torch::Tensor obs = observation_at(-8, 8);  // stage 2: the push
  const PolicyAction a =
      act(*c.expert, c.expert->normalize(obs),
          torch::tensor({c.expert->initial_option()}), ActMode::kDeterministic);
  const torch::Tensor row = obs.contiguous();
  std::vector<double> features(kAntGoalFeatures);
  const double* o = row.data_ptr<double>();
  double waypoint[2];
  antpush_waypoint(2, o, waypoint);
  EXPECT_EQ(waypoint[0], -8.0 + 3.0);  // 3 m ahead on the block's line
  EXPECT_EQ(waypoint[1], 8.0);
  ant_goal_features(o, o + 15, waypoint, features.data());
  const torch::Tensor f =
      torch::from_blob(features.data(), {1, kAntGoalFeatures}, torch::kDouble)
          .clone();
  const PolicyAction expected =
      act(*c.skill, c.skill->normalize(f), torch::tensor({1}),
          ActMode::kDeterministic);
  EXPECT_TRUE(torch::allclose(a.action, expected.action, 1e-5, 1e-6));
}

TEST(AntPushExpert, CheckpointRoundTripKeepsTheSkill) {
  Composed c = compose();
  const std::string path = testing::TempDir() + "/antpush_expert.pt";
  save_policy(path, "antpush", *c.expert, 7);
  PolicyCheckpoint loaded = load_policy(path);
  EXPECT_EQ(loaded.task, "antpush");
  EXPECT_EQ(loaded.policy->config().kind, PolicyKind::kAntPushExpert);
  const torch::Tensor obs = torch::cat(
      {observation_at(0, 0), observation_at(-8, 0), observation_at(-8, 8)});
  const torch::Tensor prev = torch::full({3}, 4, torch::kLong);
  const PolicyAction a =
      act(*c.expert, c.expert->normalize(obs), prev, ActMode::kDeterministic);
  const PolicyAction b = act(*loaded.policy, loaded.policy->normalize(obs),
                             prev, ActMode::kDeterministic);
  EXPECT_TRUE(a.action.equal(b.action));
  EXPECT_TRUE(a.option.equal(b.option));
  // Given to another task, it is refused by name.
  try {
    check_compatible(loaded, path, "ant", 27, 8);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("is for antpush (107 observations"),
              std::string::npos)
        << e.what();
  }
  // It runs whole AntPush episodes like any policy.
  test::TaskFixture f = test::load_task("antpush");
  const EpisodeStats stats = evaluate_policy(*loaded.policy, f.model, f.task, 2,
                                             5, ActMode::kDeterministic);
  EXPECT_EQ(stats.successes.size(), 2u);
  // Its options are the task's stages, step for step.
  EXPECT_DOUBLE_EQ(stats.option_agreement, 1.0);
}

TEST(AntPushExpert, RefusesASkillOfAnotherShape) {
  const Composed c = compose();
  const Policy ant = make_policy(27, 8, test::small_flat_policy());
  try {
    dynamic_cast<AntPushExpertImpl&>(*c.expert).set_skill(*ant);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("flat antgoal policy (29"),
              std::string::npos)
        << e.what();
  }
  PolicyConfig wider = test::small_flat_policy();
  wider.actor_hidden = {32};
  const Policy other = make_policy(kAntGoalFeatures, 8, wider);
  EXPECT_THROW(dynamic_cast<AntPushExpertImpl&>(*c.expert).set_skill(*other),
               std::invalid_argument);
  EXPECT_THROW(
      make_policy(27, 8, antpush_expert_config(test::small_flat_policy())),
      std::invalid_argument);
}

}  // namespace
}  // namespace hairl
