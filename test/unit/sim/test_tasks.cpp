// Observations, rewards and terminations against hand computations on chosen
// states (the gym v3 definitions in shared/notes/hairl-algorithm.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../test_helpers.h"

namespace hairl {
namespace {

using test::Scene;

TEST(Tasks, RegistryNamesKnownTasksAndRefusesOthers) {
  EXPECT_EQ(task_names(),
            (std::vector<std::string>{"ant", "antgoal", "antgoal_disabled",
                                      "antpush", "hopper", "hopper_heavy_torso",
                                      "patrol", "walker2d"}));
  try {
    make_task("cheetah");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "expected one of: ant, antgoal, antgoal_disabled, antpush, "
                  "hopper, hopper_heavy_torso, patrol, walker2d"),
              std::string::npos)
        << e.what();
  }
}

TEST(Tasks, ModelOfAnotherTaskIsRefused) {
  auto hopper = make_task("hopper");
  ModelPtr ant = load_model(test::model_path("ant.xml"));
  EXPECT_THROW(hopper->check_model(*ant), std::invalid_argument);
}

TEST(Hopper, ObservationIsQposWithoutXThenClippedQvel) {
  Scene s("hopper");
  ASSERT_EQ(s.task().observation_size(s.model()), 11);
  for (int i = 0; i < 6; ++i) {
    s.data->qpos[i] = 0.1 * (i + 1);
    s.data->qvel[i] = 0.0;
  }
  s.data->qvel[0] = 15.0;
  s.data->qvel[3] = -12.0;
  s.data->qvel[5] = 3.5;
  double obs[11];
  s.task().observe(s.model(), *s.data, obs);
  const double expected[11] = {0.2, 0.3, 0.4,   0.5, 0.6, 10.0,
                               0,   0,   -10.0, 0,   3.5};
  for (int i = 0; i < 11; ++i) EXPECT_DOUBLE_EQ(obs[i], expected[i]) << i;
}

TEST(Hopper, RewardIsForwardSpeedPlusAliveMinusControlCost) {
  Scene s("hopper");
  s.data->qpos[0] = 1.0;
  const double action[3] = {0.5, -0.5, 2.0};  // unclipped: cost uses 2.0
  const StepOutcome out =
      s.task().outcome(s.model(), *s.data, 0.992, action, 0.008);
  EXPECT_NEAR(out.reward, 0.008 / 0.008 + 1.0 - 1e-3 * (0.25 + 0.25 + 4.0),
              1e-12);
  EXPECT_FALSE(out.terminated);
}

TEST(Hopper, TerminatesOnHeightAngleAndLargeState) {
  Scene s("hopper");
  EXPECT_FALSE(s.terminated(0.008));  // the initial pose: z 1.25, upright
  s.data->qpos[1] = 0.7;              // z must be > 0.7
  EXPECT_TRUE(s.terminated(0.008));
  s.data->qpos[1] = 0.71;
  EXPECT_FALSE(s.terminated(0.008));
  s.data->qpos[2] = 0.2;  // |angle| must be < 0.2
  EXPECT_TRUE(s.terminated(0.008));
  s.data->qpos[2] = -0.19;
  EXPECT_FALSE(s.terminated(0.008));
  s.data->qvel[0] = 100.0;  // every velocity within +-100, x's too
  EXPECT_TRUE(s.terminated(0.008));
  s.data->qvel[0] = 0.0;
  s.data->qpos[0] = 500.0;  // but x position is free
  EXPECT_FALSE(s.terminated(0.008));
  s.data->qpos[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(s.terminated(0.008));
}

TEST(Walker2d, TerminatesOutsideHeightAndAngleRanges) {
  Scene s("walker2d");
  ASSERT_EQ(s.task().observation_size(s.model()), 17);
  EXPECT_FALSE(s.terminated(0.008));
  s.data->qpos[1] = 0.8;
  EXPECT_TRUE(s.terminated(0.008));
  s.data->qpos[1] = 2.0;
  EXPECT_TRUE(s.terminated(0.008));
  s.data->qpos[1] = 1.99;
  EXPECT_FALSE(s.terminated(0.008));
  s.data->qpos[2] = 1.0;
  EXPECT_TRUE(s.terminated(0.008));
  s.data->qpos[2] = -0.99;
  EXPECT_FALSE(s.terminated(0.008));
  s.data->qvel[3] = 1000.0;  // walker2d has no state bound
  EXPECT_FALSE(s.terminated(0.008));
}

TEST(Walker2d, RewardUsesItsOwnActionDimension) {
  Scene s("walker2d");
  s.data->qpos[0] = -0.016;
  const double action[6] = {1, 1, 1, 1, 1, 1};
  const StepOutcome out =
      s.task().outcome(s.model(), *s.data, 0.0, action, 0.008);
  EXPECT_NEAR(out.reward, -2.0 + 1.0 - 6e-3, 1e-12);
}

TEST(Ant, ObservationRewardAndTermination) {
  Scene s("ant");
  ASSERT_EQ(s.task().observation_size(s.model()), 27);
  double obs[27];
  s.task().observe(s.model(), *s.data, obs);
  EXPECT_DOUBLE_EQ(obs[0], 0.75);  // qpos[2]: torso height
  EXPECT_DOUBLE_EQ(obs[1], 1.0);   // qpos[3]: quaternion w
  // Progress is the torso's x from xpos; 0.05 s per step (frame skip 5).
  s.data->xpos[3] = 0.1;
  const double action[8] = {1, 0, 0, 0, 0, 0, 0, -1};
  const StepOutcome out =
      s.task().outcome(s.model(), *s.data, 0.0, action, 0.05);
  EXPECT_NEAR(out.reward, 0.1 / 0.05 + 1.0 - 0.5 * 2.0, 1e-12);
  s.data->qpos[2] = 0.2;  // inclusive range [0.2, 1.0]
  EXPECT_FALSE(s.terminated(0.008));
  s.data->qpos[2] = 0.19;
  EXPECT_TRUE(s.terminated(0.008));
  s.data->qpos[2] = 1.01;
  EXPECT_TRUE(s.terminated(0.008));
  s.data->qpos[2] = 0.5;
  s.data->qvel[7] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(s.terminated(0.008));
}

TEST(Ant, ContactForcesExtendTheObservationAndCost) {
  auto task = make_task("ant", TaskOptions{true});
  ModelPtr model = load_model(test::model_path("ant.xml"));
  EXPECT_EQ(task->observation_size(*model), 27 + 6 * 14);  // 111, as in gym
  EXPECT_TRUE(task->needs_contact_forces());
  Env env(model, std::move(task), 0);
  env.reset();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(8);
  // Let the ant drop onto the floor: contacts give non-zero cfrc_ext.
  for (int t = 0; t < 20; ++t) env.step(zero);
  const Eigen::VectorXd forces = env.observation().tail(84);
  EXPECT_GT(forces.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LE(forces.cwiseAbs().maxCoeff(), 1.0);
}

}  // namespace
}  // namespace hairl
