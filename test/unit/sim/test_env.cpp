// Env and EnvBatch: frame skip, truncation, seeding, bad input, batching.
#include <gtest/gtest.h>

#include <cstring>

#include "../test_helpers.h"
#include "hairl/sim/env_batch.h"

namespace hairl {
namespace {

Eigen::VectorXd random_action(Rng& rng, int size) {
  Eigen::VectorXd a(size);
  for (int i = 0; i < size; ++i) a[i] = rng.uniform(-1, 1);
  return a;
}

bool bitwise_equal(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(Env, StepIsFrameSkipPhysicsSteps) {
  auto f = test::load_task("hopper");
  Env env(f.model, f.task, 3);
  env.reset();
  EXPECT_DOUBLE_EQ(env.dt(), 0.008);
  // The same physics by hand: 4 mj_step with the action in ctrl.
  mjData* d = mj_copyData(nullptr, f.model.get(), &env.data());
  Eigen::VectorXd a(3);
  a << 0.3, -2.0, 0.7;  // -2 is clamped by the actuator's ctrlrange
  const double x_before = d->qpos[0];
  env.step(a);
  for (int i = 0; i < 3; ++i) d->ctrl[i] = a[i];
  for (int k = 0; k < 4; ++k) mj_step(f.model.get(), d);
  for (int i = 0; i < f.model->nq; ++i)
    EXPECT_EQ(env.data().qpos[i], d->qpos[i]);
  EXPECT_NEAR(env.last_step().reward,
              (d->qpos[0] - x_before) / 0.008 + 1 - 1e-3 * a.squaredNorm(),
              1e-12);
  mj_deleteData(d);
}

TEST(Env, ResetNoiseIsSmallUniform) {
  auto f = test::load_task("hopper");
  Env env(f.model, f.task, 11);
  double largest = 0;
  for (int e = 0; e < 20; ++e) {
    env.reset();
    for (int i = 0; i < f.model->nq; ++i) {
      largest =
          std::max(largest, std::abs(env.data().qpos[i] - f.model->qpos0[i]));
    }
    for (int i = 0; i < f.model->nv; ++i) {
      largest = std::max(largest, std::abs(env.data().qvel[i]));
    }
  }
  EXPECT_LE(largest, 5e-3);
  EXPECT_GT(largest, 4e-3);  // 220 draws of U(-5e-3, 5e-3) come near the bound
}

TEST(Env, TruncatesAtTheHorizonWithoutTerminating) {
  // The ant stands still under zero torque, so it lives to the time limit.
  auto f = test::load_task("ant");
  Env env(f.model, f.task, 0);
  env.reset();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(8);
  for (int t = 1; t < 1000; ++t) {
    const EnvStep s = env.step(zero);
    ASSERT_FALSE(s.done()) << "ended at step " << t;
  }
  const EnvStep last = env.step(zero);
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
  EXPECT_EQ(env.step_index(), 1000);
  EXPECT_THROW(env.step(zero), std::logic_error);
  env.reset();
  EXPECT_EQ(env.step_index(), 0);
  EXPECT_EQ(env.episode(), 2u);
  EXPECT_EQ(env.total_steps(), 1000u);
}

TEST(Env, TerminationEndsTheEpisode) {
  auto f = test::load_task("hopper");
  Env env(f.model, f.task, 0);
  env.reset();
  // Full torque on every joint throws the hopper over quickly.
  const Eigen::VectorXd push = Eigen::VectorXd::Constant(3, 1.0);
  int t = 0;
  while (!env.step(push).done()) ASSERT_LT(++t, 1000);
  EXPECT_TRUE(env.last_step().terminated);
  EXPECT_FALSE(env.last_step().truncated);
  EXPECT_THROW(env.step(push), std::logic_error);
}

TEST(Env, AStateMujocoHadToResetEndsTheEpisode) {
  // A blown-up state makes MuJoCo reset mjData to the model's initial
  // state, which every task would take for a healthy one (and AntPush's
  // sub-goal would go back to 0): the episode ends at that step.
  for (const char* name : {"hopper", "antpush"}) {
    SCOPED_TRACE(name);
    auto f = test::load_task(name);
    Env env(f.model, f.task, 0);
    env.reset();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(env.action_size());
    EXPECT_FALSE(env.step(zero).done());
    const_cast<mjData&>(env.data()).qvel[0] = 1e300;  // qacc goes bad
    const EnvStep step = env.step(zero);
    EXPECT_TRUE(step.terminated);
    EXPECT_GT(env.data().warning[mjWARN_BADQACC].number +
                  env.data().warning[mjWARN_BADQVEL].number,
              0);
    env.reset();
    EXPECT_FALSE(env.step(zero).done());
  }
}

TEST(Env, SameSeedSameEpisodesBitForBit) {
  auto f = test::load_task("walker2d");
  Env a(f.model, f.task, 77), b(f.model, f.task, 77), c(f.model, f.task, 78);
  Rng actions_a(1), actions_b(1);
  EXPECT_FALSE(bitwise_equal(a.reset(), c.reset()));
  b.reset();
  for (int t = 0; t < 2500; ++t) {
    const EnvStep sa = a.step(random_action(actions_a, 6));
    const EnvStep sb = b.step(random_action(actions_b, 6));
    ASSERT_TRUE(bitwise_equal(a.observation(), b.observation()))
        << "step " << t;
    ASSERT_EQ(sa.reward, sb.reward);
    if (sa.done()) {
      a.reset();
      b.reset();
    }
  }
  EXPECT_GT(a.episode(), 2u);  // several episodes were compared
  // Reseeding reproduces an episode start whatever ran before.
  Env fresh(f.model, f.task, 0);
  EXPECT_TRUE(bitwise_equal(a.reset(5), fresh.reset(5)));
}

TEST(Env, BadActionsAreRefusedAndLeaveTheEpisodeUntouched) {
  auto f = test::load_task("hopper");
  Env env(f.model, f.task, 0);
  env.reset();
  const Eigen::VectorXd before = env.observation();
  try {
    env.step(Eigen::VectorXd::Zero(2));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hopper expects 3"), std::string::npos)
        << e.what();
  }
  Eigen::VectorXd nan_action = Eigen::VectorXd::Zero(3);
  nan_action[1] = std::nan("");
  EXPECT_THROW(env.step(nan_action), std::invalid_argument);
  nan_action[1] = INFINITY;
  EXPECT_THROW(env.step(nan_action), std::invalid_argument);
  EXPECT_TRUE(bitwise_equal(env.observation(), before));
  EXPECT_EQ(env.step_index(), 0);
  EXPECT_NO_THROW(env.step(Eigen::VectorXd::Zero(3)));
  EXPECT_EQ(env.step_index(), 1);
}

// With any thread count: each thread steps a fixed slice of environments.
class EnvBatchThreads : public testing::TestWithParam<int> {};

TEST_P(EnvBatchThreads, EqualsSingleEnvsWithDerivedSeeds) {
  auto f = test::load_task("hopper");
  const int n = 5;
  const uint64_t seed = 19;
  EnvBatch batch(f.model, f.task, n, seed, GetParam());
  EXPECT_EQ(batch.threads(), GetParam());
  std::vector<std::unique_ptr<Env>> singles;
  for (int i = 0; i < n; ++i) {
    singles.push_back(
        std::make_unique<Env>(f.model, f.task, derive_seed(seed, i)));
  }
  batch.reset();
  for (int i = 0; i < n; ++i) singles[i]->reset();
  Rng rng(4);
  RowMatrix actions(n, 3);
  int episodes_ended = 0;
  for (int t = 0; t < 400; ++t) {
    for (int k = 0; k < actions.size(); ++k)
      actions.data()[k] = rng.uniform(-1, 1);
    const BatchStep& step = batch.step(actions);
    for (int i = 0; i < n; ++i) {
      const EnvStep s = singles[i]->step(actions.row(i).transpose());
      ASSERT_EQ(step.rewards[i], s.reward);
      ASSERT_EQ(step.terminated[i], s.terminated);
      if (s.done()) {
        ++episodes_ended;
        ASSERT_TRUE(bitwise_equal(step.final_observations.row(i).transpose(),
                                  singles[i]->observation()));
        singles[i]->reset();
      }
      ASSERT_TRUE(bitwise_equal(batch.observations().row(i).transpose(),
                                singles[i]->observation()))
          << "env " << i << " step " << t;
    }
  }
  EXPECT_GT(episodes_ended, n);  // auto-reset was exercised
}

INSTANTIATE_TEST_SUITE_P(Threads, EnvBatchThreads, testing::Values(1, 2, 3));

TEST(EnvBatch, RefusesWrongShapeBeforeSteppingAnything) {
  auto f = test::load_task("hopper");
  EnvBatch batch(f.model, f.task, 2, 0);
  const RowMatrix start = batch.reset();
  EXPECT_THROW(batch.step(RowMatrix::Zero(3, 3)), std::invalid_argument);
  RowMatrix actions = RowMatrix::Zero(2, 3);
  actions(1, 2) = NAN;
  EXPECT_THROW(batch.step(actions), std::invalid_argument);
  EXPECT_EQ(batch.observations(), start);
  EXPECT_EQ(batch.env(0).step_index(), 0);
  EXPECT_THROW(EnvBatch(f.model, f.task, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace hairl
