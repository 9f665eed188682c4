// AntPush and its locomotion skill AntGoal: the compiled model against the
// authors' construction, the top-down view, reward and termination on
// scripted states, the reset distribution, and the composed expert's
// stages and features.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "../../command.h"
#include "../test_helpers.h"

namespace hairl {
namespace {

constexpr int kView = 29;  // the view's offset in the observation

using test::Scene;

double view(const std::vector<double>& obs, int row, int col, int channel) {
  return obs[kView + (row * 5 + col) * 3 + channel];
}

TEST(AntPush, ModelMatchesTheAuthorsMazeConstruction) {
  const std::string reference = test::reference_dir();
  if (reference.empty()) GTEST_SKIP() << "../shared/reference is absent";
  const std::string built = testing::TempDir() + "/maze_env_push.xml";
  const test::CommandResult run = test::run_command(
      "/usr/bin/python3 " HAIRL_TEST_DATA_DIR "/maze_env_xml.py " + reference +
      "/antpush " + built + " 2>&1");
  ASSERT_EQ(run.status, 0) << run.output;
  ModelPtr theirs = load_model(built);
  Scene scene("antpush");
  const mjModel& ours = scene.model();
  ASSERT_EQ(ours.nq, theirs->nq);
  ASSERT_EQ(ours.nv, theirs->nv);
  ASSERT_EQ(ours.nu, theirs->nu);
  ASSERT_EQ(ours.nbody, theirs->nbody);
  ASSERT_EQ(ours.ngeom, theirs->ngeom);
  ASSERT_EQ(ours.njnt, theirs->njnt);
  EXPECT_EQ(ours.opt.timestep, 0.02);
  EXPECT_EQ(ours.opt.timestep, theirs->opt.timestep);
  EXPECT_EQ(ours.opt.integrator, mjINT_RK4);
  EXPECT_EQ(ours.opt.integrator, theirs->opt.integrator);
  const auto near = [](const mjtNum* a, const mjtNum* b, int n) {
    for (int i = 0; i < n; ++i) {
      if (std::abs(a[i] - b[i]) > 1e-9) return false;
    }
    return true;
  };
  for (int g = 0; g < ours.ngeom; ++g) {
    SCOPED_TRACE(mj_id2name(&ours, mjOBJ_GEOM, g));
    EXPECT_STREQ(mj_id2name(&ours, mjOBJ_GEOM, g),
                 mj_id2name(theirs.get(), mjOBJ_GEOM, g));
    EXPECT_EQ(ours.geom_type[g], theirs->geom_type[g]);
    EXPECT_EQ(ours.geom_bodyid[g], theirs->geom_bodyid[g]);
    EXPECT_EQ(ours.geom_contype[g], theirs->geom_contype[g]);
    EXPECT_EQ(ours.geom_conaffinity[g], theirs->geom_conaffinity[g]);
    EXPECT_EQ(ours.geom_condim[g], theirs->geom_condim[g]);
    EXPECT_TRUE(near(ours.geom_size + 3 * g, theirs->geom_size + 3 * g, 3));
    EXPECT_TRUE(near(ours.geom_pos + 3 * g, theirs->geom_pos + 3 * g, 3));
    EXPECT_TRUE(near(ours.geom_quat + 4 * g, theirs->geom_quat + 4 * g, 4));
    EXPECT_TRUE(near(ours.geom_solimp + mjNIMP * g,
                     theirs->geom_solimp + mjNIMP * g, mjNIMP));
    EXPECT_TRUE(near(ours.geom_solref + mjNREF * g,
                     theirs->geom_solref + mjNREF * g, mjNREF));
    EXPECT_TRUE(
        near(ours.geom_friction + 3 * g, theirs->geom_friction + 3 * g, 3));
    EXPECT_NEAR(ours.geom_margin[g], theirs->geom_margin[g], 1e-12);
  }
  EXPECT_DOUBLE_EQ(ours.geom_solimp[0], 0.995);  // maze_env's block default
  for (int b = 0; b < ours.nbody; ++b) {
    SCOPED_TRACE(b);
    EXPECT_EQ(ours.body_parentid[b], theirs->body_parentid[b]);
    EXPECT_TRUE(near(ours.body_pos + 3 * b, theirs->body_pos + 3 * b, 3));
    EXPECT_NEAR(ours.body_mass[b], theirs->body_mass[b], 1e-12);
    EXPECT_TRUE(
        near(ours.body_inertia + 3 * b, theirs->body_inertia + 3 * b, 3));
  }
  const int block = mj_name2id(&ours, mjOBJ_BODY, "movable_2_2");
  EXPECT_EQ(block, mj_name2id(theirs.get(), mjOBJ_BODY, "movable_2_2"));
  EXPECT_NEAR(ours.body_mass[block], 0.0002, 1e-12);
  for (int j = 0; j < ours.njnt; ++j) {
    SCOPED_TRACE(mj_id2name(&ours, mjOBJ_JOINT, j));
    EXPECT_STREQ(mj_id2name(&ours, mjOBJ_JOINT, j),
                 mj_id2name(theirs.get(), mjOBJ_JOINT, j));
    EXPECT_EQ(ours.jnt_type[j], theirs->jnt_type[j]);
    EXPECT_EQ(ours.jnt_limited[j], theirs->jnt_limited[j]);
    EXPECT_TRUE(near(ours.jnt_axis + 3 * j, theirs->jnt_axis + 3 * j, 3));
    EXPECT_TRUE(near(ours.jnt_range + 2 * j, theirs->jnt_range + 2 * j, 2));
    EXPECT_NEAR(ours.jnt_margin[j], theirs->jnt_margin[j], 1e-12);
  }
  EXPECT_EQ(ours.jnt_type[ours.njnt - 1], mjJNT_SLIDE);
  EXPECT_FALSE(ours.jnt_limited[ours.njnt - 1]);
  EXPECT_TRUE(near(ours.dof_damping, theirs->dof_damping, ours.nv));
  EXPECT_TRUE(near(ours.dof_armature, theirs->dof_armature, ours.nv));
  for (int a = 0; a < ours.nu; ++a) {
    EXPECT_EQ(ours.actuator_trnid[2 * a], theirs->actuator_trnid[2 * a]);
    EXPECT_NEAR(ours.actuator_gear[6 * a], theirs->actuator_gear[6 * a], 0);
    EXPECT_TRUE(near(ours.actuator_ctrlrange + 2 * a,
                     theirs->actuator_ctrlrange + 2 * a, 2));
  }
  // The same controls from the same state: the same trajectory, through
  // contacts with the floor.
  mjData* a = mj_makeData(&ours);
  mjData* b = mj_makeData(theirs.get());
  for (int t = 0; t < 100; ++t) {
    for (int i = 0; i < ours.nu; ++i) a->ctrl[i] = b->ctrl[i] = std::sin(t + i);
    mj_step(&ours, a);
    mj_step(theirs.get(), b);
  }
  EXPECT_TRUE(near(a->qpos, b->qpos, ours.nq));
  EXPECT_TRUE(near(a->qvel, b->qvel, ours.nv));
  mj_deleteData(a);
  mj_deleteData(b);
}

TEST(AntPush, ObservationHoldsAntStateViewTimeAndGoal) {
  Scene scene("antpush");
  ASSERT_EQ(scene.task().observation_size(scene.model()), 107);
  for (int i = 0; i < 17; ++i) scene.data->qpos[i] += 0.01 * i;
  for (int i = 0; i < 16; ++i) scene.data->qvel[i] = 0.1 * i;
  scene.data->userdata[1] = 7;  // t
  mj_forward(scene.fixture.model.get(), scene.data);
  const std::vector<double> obs = scene.observe();
  for (int i = 0; i < 15; ++i) EXPECT_EQ(obs[i], scene.data->qpos[i]);
  for (int i = 0; i < 14; ++i) EXPECT_EQ(obs[15 + i], scene.data->qvel[i]);
  EXPECT_DOUBLE_EQ(obs[104], 0.007);
  EXPECT_EQ(obs[105], 0.0);
  EXPECT_EQ(obs[106], 19.0);
}

TEST(AntPush, TopDownViewAtACellCentre) {
  Scene scene("antpush");
  scene.place(0, 0);  // the robot's start cell: view[r][c] is map[r - 1][c]
  const std::vector<double> obs = scene.observe();
  const int walls[5][5] = {{0, 0, 0, 0, 0},
                           {1, 1, 1, 1, 1},
                           {1, 0, 0, 1, 1},
                           {1, 0, 0, 0, 1},
                           {1, 1, 0, 1, 1}};
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) {
      SCOPED_TRACE(std::to_string(r) + ", " + std::to_string(c));
      EXPECT_NEAR(view(obs, r, c, 0), walls[r][c], 1e-12);
      EXPECT_EQ(view(obs, r, c, 1), 0.0);  // no chasms in Push
      EXPECT_NEAR(view(obs, r, c, 2), r == 3 && c == 2 ? 1.0 : 0.0, 1e-12);
    }
  }
}

TEST(AntPush, TopDownViewSpillsAtACellEdge) {
  Scene scene("antpush");
  scene.place(4, 0);  // on the edge between the start cell and the wall
  const std::vector<double> obs = scene.observe();
  // Row 2 (the robot's row, map row 1: walls at x = -16, 8, 16): each wall
  // is split half and half between two columns; the wall at -16 sits at
  // column position 0.0 and loses its left half outside the view.
  EXPECT_NEAR(view(obs, 2, 0, 0), 0.5, 1e-12);
  EXPECT_NEAR(view(obs, 2, 1, 0), 0.0, 1e-12);
  EXPECT_NEAR(view(obs, 2, 2, 0), 0.5, 1e-12);
  EXPECT_NEAR(view(obs, 2, 3, 0), 1.0, 1e-12);
  EXPECT_NEAR(view(obs, 2, 4, 0), 0.5, 1e-12);
  // The block at (0, 8): half a cell left of the robot, one row up.
  EXPECT_NEAR(view(obs, 3, 1, 2), 0.5, 1e-12);
  EXPECT_NEAR(view(obs, 3, 2, 2), 0.5, 1e-12);
}

TEST(AntPush, TopDownViewOfTheBlockHalfACellAway) {
  Scene scene("antpush");
  scene.place(-4, 8);  // half a cell left of the block
  const std::vector<double> obs = scene.observe();
  EXPECT_NEAR(view(obs, 2, 2, 2), 0.5, 1e-12);
  EXPECT_NEAR(view(obs, 2, 3, 2), 0.5, 1e-12);
  double total = 0;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) total += view(obs, r, c, 2);
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  // The block follows its slide joints.
  scene.data->qpos[15] = 2.0;  // block at (2, 8): 0.75 of a cell right
  mj_forward(scene.fixture.model.get(), scene.data);
  const std::vector<double> moved = scene.observe();
  EXPECT_NEAR(view(moved, 2, 2, 2), 0.25, 1e-12);
  EXPECT_NEAR(view(moved, 2, 3, 2), 0.75, 1e-12);
}

TEST(AntPush, TopDownViewKeepsThePythonsTruncationBelowRowZero) {
  Scene scene("antpush");
  // At (0, 14) the bottom wall row (y = -8) is 22 below: row position
  // 2 + (-22 + 4) / 8 = -0.25. Python's int() gives 0 and % 1 gives 0.75,
  // so 0.75 lands in row 0 and 0.25 in row 1 (a floor would put 0.25 in
  // row 0): the authors' observation, kept.
  scene.place(0, 14);
  const std::vector<double> obs = scene.observe();
  EXPECT_NEAR(view(obs, 0, 2, 0), 0.75, 1e-12);
  EXPECT_NEAR(view(obs, 1, 2, 0), 0.25, 1e-12);
  // Map row 1 (y = 0, row position 0.75) also lands in rows 0 and 1: at
  // x = 8 both rows' walls count, so row 0 holds 1.5 there.
  EXPECT_NEAR(view(obs, 0, 3, 0), 0.75 + 0.75, 1e-12);
  EXPECT_NEAR(view(obs, 1, 3, 0), 0.25 + 0.25, 1e-12);
}

TEST(AntPush, RewardFollowsTheSubGoals) {
  Scene scene("antpush");
  const Task& task = scene.task();
  const std::vector<double> action(8, 0.5);  // control cost 5e-3 * 2 = 0.01
  scene.data->userdata[0] = 0;               // heading for (-8, 0)
  scene.place(0, 0);
  const double before = task.progress(scene.model(), *scene.data);
  EXPECT_DOUBLE_EQ(before, 8.0);
  scene.place(-5, 0);  // 3 from (-8, 0): within 3.5, the next sub-goal
  StepOutcome out =
      task.outcome(scene.model(), *scene.data, before, action.data(), 0.1);
  EXPECT_NEAR(out.reward, 8.0 - 3.0 - 0.01, 1e-12);
  EXPECT_FALSE(out.terminated);
  EXPECT_EQ(scene.data->userdata[0], 1);
  EXPECT_EQ(scene.data->userdata[1], 1);  // t
  // Progress is now measured to (-8, 8).
  EXPECT_DOUBLE_EQ(task.progress(scene.model(), *scene.data),
                   std::hypot(3.0, 8.0));
  // Moving away costs.
  scene.place(-4, 0);
  const double b2 = std::hypot(3.0, 8.0);
  out = task.outcome(scene.model(), *scene.data, b2, action.data(), 0.1);
  EXPECT_NEAR(out.reward, b2 - std::hypot(4.0, 8.0) - 0.01, 1e-12);
  EXPECT_EQ(scene.data->userdata[0], 1);
  // The last sub-goal index (3) heads for the goal and never switches.
  scene.data->userdata[0] = 3;
  scene.place(0, 12);
  EXPECT_DOUBLE_EQ(task.progress(scene.model(), *scene.data), 7.0);
  scene.place(0, 14.5);  // 4.5 from the goal: not yet
  out = task.outcome(scene.model(), *scene.data, 7.0, action.data(), 0.1);
  EXPECT_NEAR(out.reward, 2.5 - 0.01, 1e-12);
  EXPECT_FALSE(out.terminated);
  EXPECT_FALSE(out.success);
  EXPECT_EQ(scene.data->userdata[0], 3);
  scene.place(0, 15.5);  // 3.5 from the goal: +100 and the end
  out = task.outcome(scene.model(), *scene.data, 4.5, action.data(), 0.1);
  EXPECT_NEAR(out.reward, 100.0 + 1.0 - 0.01, 1e-12);
  EXPECT_TRUE(out.terminated);
  EXPECT_TRUE(out.success);
}

TEST(AntPush, TerminatesWhenTheTorsoLeavesItsHeights) {
  Scene scene("antpush");
  const std::vector<double> action(8, 0.0);
  const auto terminated = [&](double z) {
    scene.data->userdata[0] = 0;
    scene.data->qpos[2] = z;
    return scene.task()
        .outcome(scene.model(), *scene.data, 8.0, action.data(), 0.1)
        .terminated;
  };
  EXPECT_FALSE(terminated(0.55));
  EXPECT_FALSE(terminated(0.31));
  EXPECT_FALSE(terminated(0.99));
  EXPECT_TRUE(terminated(0.3));  // a fall: terminated, no success
  EXPECT_TRUE(terminated(0.2));
  EXPECT_TRUE(terminated(1.0));
  EXPECT_TRUE(terminated(std::numeric_limits<double>::quiet_NaN()));
}

TEST(AntPush, ResetDistributionMatchesTheAuthors) {
  test::TaskFixture f = test::load_task("antpush");
  Env env(f.model, f.task, 11);
  const int n = 3000;
  int starts[3] = {0, 0, 0};
  double offset_sum[3][2] = {}, offset_sq[3][2] = {};
  double vel_sq = 0, z_min = 1e9, z_max = -1e9;
  const double sub_goals[3][2] = {{0, 0}, {-8, 0}, {-8, 8}};
  for (int e = 0; e < n; ++e) {
    const Eigen::VectorXd& obs = env.reset();
    const mjData& d = env.data();
    const int s = static_cast<int>(d.userdata[0]);
    ASSERT_GE(s, 0);
    ASSERT_LE(s, 2);
    ++starts[s];
    for (int k = 0; k < 2; ++k) {
      const double off = obs[k] - sub_goals[s][k];
      ASSERT_LE(std::abs(off), 2.0);
      offset_sum[s][k] += off;
      offset_sq[s][k] += off * off;
    }
    EXPECT_EQ(d.qpos[15], 0.0);  // the block at rest at its start
    EXPECT_EQ(d.qpos[16], 0.0);
    EXPECT_EQ(d.qvel[14], 0.0);
    EXPECT_EQ(obs[104], 0.0);
    vel_sq += obs[15] * obs[15];
    z_min = std::min(z_min, obs[2]);
    z_max = std::max(z_max, obs[2]);
  }
  for (int s = 0; s < 3; ++s) {
    SCOPED_TRACE(s);
    // Binomial(3000, 1/3): std 25.8, so +-100 is about 4 sigma.
    EXPECT_NEAR(starts[s], n / 3.0, 100);
    for (int k = 0; k < 2; ++k) {
      const double mean = offset_sum[s][k] / starts[s];
      const double var = offset_sq[s][k] / starts[s] - mean * mean;
      EXPECT_NEAR(mean, 0.0, 0.15);  // U(-2, 2)
      EXPECT_NEAR(std::sqrt(var), 4 / std::sqrt(12.0), 0.08);
    }
  }
  EXPECT_NEAR(std::sqrt(vel_sq / n), 0.1, 0.01);  // N(0, 0.1) on qvel
  EXPECT_GE(z_min, 0.65);                         // 0.75 + U(-0.1, 0.1)
  EXPECT_LE(z_max, 0.85);
  EXPECT_LT(z_min, 0.66);
  EXPECT_GT(z_max, 0.84);
}

TEST(AntPush, StepsCountTimeAndTruncateAtOneThousand) {
  test::TaskFixture f = test::load_task("antpush");
  Env env(f.model, f.task, 3);
  env.reset();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(8);
  EXPECT_DOUBLE_EQ(env.dt(), 0.1);
  for (int t = 1; t <= 3; ++t) env.step(zero);
  EXPECT_DOUBLE_EQ(env.observation()[104], 0.003);
  // The state (sub-goal and time included) restores bit for bit.
  const EnvState saved = env.state();
  const EnvStep a = env.step(zero);
  const Eigen::VectorXd after = env.observation();
  env.set_state(saved);
  const EnvStep b = env.step(zero);
  EXPECT_EQ(a.reward, b.reward);
  EXPECT_EQ(after, env.observation());
  EnvStep last;
  while (!(last = env.step(zero)).done()) {
  }
  EXPECT_EQ(env.step_index(), 1000);  // a resting ant stays up
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
}

TEST(AntPush, ComposedExpertStagesAdvanceAndNeverGoBack) {
  const int none = kAntPushStages;  // the initial option
  Scene scene("antpush");
  // The stage of the ant at (x, y) with the block moved `block` metres right.
  const auto stage = [&](double x, double y, int previous, double block = 0) {
    scene.data->qpos[15] = block;
    scene.place(x, y);
    return antpush_stage(scene.observe().data(), previous);
  };
  EXPECT_EQ(stage(0, 0, none), 0);   // start region 0
  EXPECT_EQ(stage(-8, 0, none), 1);  // start region 1
  EXPECT_EQ(stage(-8, 8, none), 2);  // start region 2
  EXPECT_EQ(stage(-3.9, 1, 0), 0);   // still in the start cell
  EXPECT_EQ(stage(-4.1, 1, 0), 1);   // in the left column
  EXPECT_EQ(stage(-8, 7.4, 1), 1);   // not yet in line with the block
  EXPECT_EQ(stage(-8, 7.6, 1), 2);   // pushing
  // The block, read from the view, must be 3.5 m right of its start.
  EXPECT_EQ(stage(-2, 8, 2, 3.4), 2);
  EXPECT_EQ(stage(-2, 8, 2, 3.6), 3);  // cleared: to the goal
  EXPECT_EQ(stage(-3, 9, 3), 3);       // never going back
  EXPECT_EQ(stage(0.0, 13, none), 3);  // past the block's row
  double waypoint[2];
  const double at[2] = {-6.0, 7.0};
  antpush_waypoint(0, at, waypoint);
  EXPECT_EQ(waypoint[0], -8.0);
  EXPECT_EQ(waypoint[1], 0.0);
  antpush_waypoint(2, at, waypoint);  // along the block's line, ahead
  EXPECT_EQ(waypoint[0], -3.0);
  EXPECT_EQ(waypoint[1], 8.0);
  antpush_waypoint(3, at, waypoint);
  EXPECT_EQ(waypoint[1], 19.0);
  EXPECT_THROW(antpush_waypoint(4, at, waypoint), std::invalid_argument);
}

TEST(AntGoal, FeaturesDoNotDependOnTheHeading) {
  Scene scene("antgoal");
  for (int i = 7; i < 15; ++i) scene.data->qpos[i] = 0.05 * i;
  for (int i = 0; i < 14; ++i) scene.data->qvel[i] = 0.1 * (i + 1);
  const double goal[2] = {3.0, 1.0};
  std::vector<double> base(kAntGoalFeatures), turned(kAntGoalFeatures);
  ant_goal_features(scene.data->qpos, scene.data->qvel, goal, base.data());
  // Turn the ant, its world-frame velocity and the goal by 0.7 rad about z.
  const double yaw = 0.7, c = std::cos(yaw), s = std::sin(yaw);
  std::vector<double> qpos(scene.data->qpos, scene.data->qpos + 15);
  std::vector<double> qvel(scene.data->qvel, scene.data->qvel + 14);
  const double turn[4] = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  double q[4];
  mju_mulQuat(q, turn, scene.data->qpos + 3);
  std::copy(q, q + 4, qpos.begin() + 3);
  qvel[0] = c * scene.data->qvel[0] - s * scene.data->qvel[1];
  qvel[1] = s * scene.data->qvel[0] + c * scene.data->qvel[1];
  const double turned_goal[2] = {c * 3.0 - s * 1.0, s * 3.0 + c * 1.0};
  ant_goal_features(qpos.data(), qvel.data(), turned_goal, turned.data());
  for (int i = 0; i < kAntGoalFeatures; ++i) {
    EXPECT_NEAR(base[i], turned[i], 1e-12) << i;
  }
  // The same orientation as -q, or off the unit sphere (the reset's noise):
  // the same features.
  std::vector<double> flipped(scene.data->qpos, scene.data->qpos + 15);
  for (int i = 3; i < 7; ++i) flipped[i] *= -1.05;
  std::vector<double> again(kAntGoalFeatures);
  ant_goal_features(flipped.data(), scene.data->qvel, goal, again.data());
  for (int i = 1; i < kAntGoalFeatures; ++i) {
    EXPECT_NEAR(base[i], again[i], 1e-12) << i;
  }
  EXPECT_GT(base[1], 0.0);  // w of the heading-free orientation
  // The goal offset: (3, 1) from an unturned ant at the origin.
  EXPECT_NEAR(base[27], 3.0, 1e-12);
  EXPECT_NEAR(base[28], 1.0, 1e-12);
  // Clipped to 5 m.
  const double far[2] = {30.0, 40.0};
  ant_goal_features(scene.data->qpos, scene.data->qvel, far, base.data());
  EXPECT_NEAR(base[27], 3.0, 1e-12);
  EXPECT_NEAR(base[28], 4.0, 1e-12);
}

TEST(AntGoal, RewardsProgressToEachGoalInTurn) {
  test::TaskFixture f = test::load_task("antgoal");
  Env env(f.model, f.task, 5);
  env.reset();
  mjData& d = const_cast<mjData&>(env.data());
  const double* goal = d.userdata + 1;
  const double first = std::hypot(goal[0] - d.qpos[0], goal[1] - d.qpos[1]);
  EXPECT_GE(first, 1.5 - 0.15);
  EXPECT_LE(first, 8.0 + 0.15);
  // Put the ant 0.5 from its goal: the next step's progress is the
  // distance change over dt, then the next goal.
  const double before = f.task->progress(*f.model, d);
  d.qpos[0] = goal[0] - 0.5;
  d.qpos[1] = goal[1];
  const std::vector<double> zero(8, 0.0);
  const StepOutcome out =
      f.task->outcome(*f.model, d, before, zero.data(), 0.1);
  EXPECT_NEAR(out.reward, (before - 0.5) / 0.1 + 0.5, 1e-9);
  EXPECT_EQ(d.userdata[0], 1);
}

// The torso's height bounds: (0.38, 0.9) for antgoal, (0.3, 0.9) for the
// disabled ant, whose shorter back legs carry it lower.
TEST(AntGoal, EndsWhenTheTorsoLeavesItsHeightBounds) {
  for (const auto& [name, low] :
       {std::pair<std::string, double>{"antgoal", 0.38},
        std::pair<std::string, double>{"antgoal_disabled", 0.3}}) {
    SCOPED_TRACE(name);
    test::TaskFixture f = test::load_task(name);
    Env env(f.model, f.task, 5);
    env.reset();
    mjData& d = const_cast<mjData&>(env.data());
    const std::vector<double> zero(8, 0.0);
    const auto ends_at = [&](double z) {
      d.qpos[2] = z;
      const double before = f.task->progress(*f.model, d);
      return f.task->outcome(*f.model, d, before, zero.data(), 0.1).terminated;
    };
    EXPECT_FALSE(ends_at(low + 0.01));
    EXPECT_TRUE(ends_at(low - 0.01));
    EXPECT_FALSE(ends_at(0.89));
    EXPECT_TRUE(ends_at(0.91));
  }
}

}  // namespace
}  // namespace hairl
