// The package's own models against gym's (../shared/reference/gym): the same
// compiled model and the same trajectories under MuJoCo 2.2.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "../test_helpers.h"
#include "hairl/core/random.h"
#include "hairl/sim/model.h"
#include "hairl/sim/task.h"

namespace hairl {
namespace {

constexpr double kStructureTolerance = 1e-9;
constexpr double kTrajectoryTolerance = 1e-6;

class ModelParity : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    const std::string reference = test::reference_dir();
    if (reference.empty()) {
      GTEST_SKIP() << "reference folder absent (" << HAIRL_REFERENCE_DIR
                   << "): gym model parity not checked";
    }
    const std::string file = std::string(GetParam()) + ".xml";
    ours_ = load_model(test::model_path(file));
    gym_ = load_model(reference + "/gym/" + file);
  }
  ModelPtr ours_, gym_;
};

// Compares `count` values of one compiled array.
void expect_array_near(const char* what, const mjtNum* ours, const mjtNum* gym,
                       int count) {
  for (int i = 0; i < count; ++i) {
    EXPECT_NEAR(ours[i], gym[i], kStructureTolerance)
        << what << "[" << i << "]";
  }
}

// Quaternions q and -q are the same rotation.
void expect_quaternions_near(const char* what, const mjtNum* ours,
                             const mjtNum* gym, int count) {
  for (int q = 0; q < count; ++q) {
    double dot = 0;
    for (int k = 0; k < 4; ++k) dot += ours[4 * q + k] * gym[4 * q + k];
    const double sign = dot < 0 ? -1.0 : 1.0;
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(ours[4 * q + k], sign * gym[4 * q + k], kStructureTolerance)
          << what << "[" << q << "]";
    }
  }
}

// Every compiled quantity of `a` against `b`'s, but the mass and inertia
// of body `mass_body` (-1: none skipped).
void expect_same_model(const mjModel& a, const mjModel& b, int mass_body = -1) {
  ASSERT_EQ(a.nq, b.nq);
  ASSERT_EQ(a.nv, b.nv);
  ASSERT_EQ(a.nu, b.nu);
  ASSERT_EQ(a.nbody, b.nbody);
  ASSERT_EQ(a.njnt, b.njnt);
  ASSERT_EQ(a.ngeom, b.ngeom);
  EXPECT_EQ(a.opt.timestep, b.opt.timestep);
  EXPECT_EQ(a.opt.integrator, b.opt.integrator);
  for (int i = 0; i < a.nbody; ++i)
    EXPECT_EQ(a.body_parentid[i], b.body_parentid[i]);
  expect_array_near("body_pos", a.body_pos, b.body_pos, 3 * a.nbody);
  expect_quaternions_near("body_quat", a.body_quat, b.body_quat, a.nbody);
  expect_array_near("body_ipos", a.body_ipos, b.body_ipos, 3 * a.nbody);
  expect_quaternions_near("body_iquat", a.body_iquat, b.body_iquat, a.nbody);
  for (int i = 0; i < a.nbody; ++i) {
    if (i == mass_body) continue;
    expect_array_near("body_mass", a.body_mass + i, b.body_mass + i, 1);
    expect_array_near("body_inertia", a.body_inertia + 3 * i,
                      b.body_inertia + 3 * i, 3);
  }
  for (int i = 0; i < a.ngeom; ++i) {
    EXPECT_EQ(a.geom_type[i], b.geom_type[i]) << "geom " << i;
    EXPECT_EQ(a.geom_bodyid[i], b.geom_bodyid[i]) << "geom " << i;
    EXPECT_EQ(a.geom_contype[i], b.geom_contype[i]) << "geom " << i;
    EXPECT_EQ(a.geom_conaffinity[i], b.geom_conaffinity[i]) << "geom " << i;
    EXPECT_EQ(a.geom_condim[i], b.geom_condim[i]) << "geom " << i;
  }
  expect_array_near("geom_size", a.geom_size, b.geom_size, 3 * a.ngeom);
  expect_array_near("geom_pos", a.geom_pos, b.geom_pos, 3 * a.ngeom);
  expect_quaternions_near("geom_quat", a.geom_quat, b.geom_quat, a.ngeom);
  expect_array_near("geom_friction", a.geom_friction, b.geom_friction,
                    3 * a.ngeom);
  expect_array_near("geom_margin", a.geom_margin, b.geom_margin, a.ngeom);
  expect_array_near("geom_solref", a.geom_solref, b.geom_solref,
                    mjNREF * a.ngeom);
  expect_array_near("geom_solimp", a.geom_solimp, b.geom_solimp,
                    mjNIMP * a.ngeom);
  for (int i = 0; i < a.njnt; ++i) {
    EXPECT_EQ(a.jnt_type[i], b.jnt_type[i]) << "joint " << i;
    EXPECT_EQ(a.jnt_limited[i], b.jnt_limited[i]) << "joint " << i;
    EXPECT_STREQ(mj_id2name(&a, mjOBJ_JOINT, i),
                 mj_id2name(&b, mjOBJ_JOINT, i));
  }
  expect_array_near("jnt_axis", a.jnt_axis, b.jnt_axis, 3 * a.njnt);
  expect_array_near("jnt_pos", a.jnt_pos, b.jnt_pos, 3 * a.njnt);
  expect_array_near("jnt_range", a.jnt_range, b.jnt_range, 2 * a.njnt);
  expect_array_near("jnt_margin", a.jnt_margin, b.jnt_margin, a.njnt);
  expect_array_near("qpos0", a.qpos0, b.qpos0, a.nq);
  expect_array_near("dof_armature", a.dof_armature, b.dof_armature, a.nv);
  expect_array_near("dof_damping", a.dof_damping, b.dof_damping, a.nv);
  for (int i = 0; i < a.nu; ++i) {
    EXPECT_EQ(a.actuator_trnid[2 * i], b.actuator_trnid[2 * i])
        << "actuator " << i;
    EXPECT_EQ(a.actuator_ctrllimited[i], b.actuator_ctrllimited[i]);
  }
  expect_array_near("actuator_gear", a.actuator_gear, b.actuator_gear,
                    6 * a.nu);
  expect_array_near("actuator_ctrlrange", a.actuator_ctrlrange,
                    b.actuator_ctrlrange, 2 * a.nu);
}

TEST_P(ModelParity, CompiledModelsAreEqual) {
  expect_same_model(*ours_, *gym_);
}

TEST_P(ModelParity, SameTrajectoriesUnderTheSameControls) {
  const mjModel* a = ours_.get();
  const mjModel* b = gym_.get();
  mjData* da = mj_makeData(a);
  mjData* db = mj_makeData(b);
  Rng rng(2024);
  double worst = 0;
  for (int t = 0; t < 200; ++t) {
    for (int i = 0; i < a->nu; ++i)
      da->ctrl[i] = db->ctrl[i] = rng.uniform(-1, 1);
    mj_step(a, da);
    mj_step(b, db);
    for (int i = 0; i < a->nq; ++i)
      worst = std::max(worst, std::abs(da->qpos[i] - db->qpos[i]));
    for (int i = 0; i < a->nv; ++i)
      worst = std::max(worst, std::abs(da->qvel[i] - db->qvel[i]));
  }
  EXPECT_LE(worst, kTrajectoryTolerance) << "largest qpos/qvel difference";
  // The controls must have moved the robot, or the comparison proves little.
  double moved = 0;
  for (int i = 0; i < a->nq; ++i) moved += std::abs(da->qpos[i] - a->qpos0[i]);
  EXPECT_GT(moved, 0.1);
  mj_deleteData(da);
  mj_deleteData(db);
}

INSTANTIATE_TEST_SUITE_P(Gym, ModelParity,
                         ::testing::Values("hopper", "walker2d", "ant"));

TEST(Models, LoadErrorCarriesMujocoText) {
  try {
    load_model("/nonexistent/robot.xml");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.xml"),
              std::string::npos)
        << e.what();
  }
}

TEST(Models, InitialHeightsAreTheGymOnes) {
  // A model with absolute positions can load in local mode and be silently
  // wrong: the torso heights pin it down (toolchain notes, pitfall 10).
  for (auto [file, height] :
       {std::pair{"hopper.xml", 1.25}, std::pair{"walker2d.xml", 1.25},
        std::pair{"ant.xml", 0.75}}) {
    ModelPtr model = load_model(test::model_path(file));
    mjData* data = mj_makeData(model.get());
    mj_forward(model.get(), data);
    EXPECT_NEAR(data->xpos[3 * 1 + 2], height, 1e-12) << file;
    mj_deleteData(data);
  }
}

// The changed-dynamics variant: hopper.xml with the torso twice as heavy,
// nothing else changed; a task of the same base (observations, actions,
// reward) as hopper's.
TEST(Models, TheHeavyTorsoHopperDiffersOnlyInItsTorsosMass) {
  const ModelPtr hopper = load_model(test::model_path("hopper.xml"));
  const ModelPtr heavy = load_model(test::model_path("hopper_heavy_torso.xml"));
  const int torso = mj_name2id(hopper.get(), mjOBJ_BODY, "torso");
  ASSERT_GE(torso, 0);
  expect_same_model(*heavy, *hopper, torso);
  EXPECT_NEAR(heavy->body_mass[torso], 2 * hopper->body_mass[torso], 1e-9);
  EXPECT_NEAR(hopper->body_mass[torso], 3.6652, 1e-4);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(heavy->body_inertia[3 * torso + k],
                2 * hopper->body_inertia[3 * torso + k], 1e-12);
  }
  const std::unique_ptr<Task> task = make_task("hopper_heavy_torso");
  EXPECT_EQ(task->model_file(), "hopper_heavy_torso.xml");
  EXPECT_EQ(task->base_task(), "hopper");
  EXPECT_TRUE(same_base_task("hopper", "hopper_heavy_torso"));
  EXPECT_TRUE(same_base_task("walker2d", "walker2d"));
  EXPECT_FALSE(same_base_task("hopper", "walker2d"));
  EXPECT_THROW(same_base_task("hopper", "hoper"), std::invalid_argument);
}

// The rows (of `width` values) where two models' arrays differ.
std::set<int> rows_that_differ(const mjtNum* a, const mjtNum* b, int rows,
                               int width) {
  std::set<int> differ;
  for (int i = 0; i < rows * width; ++i) {
    if (std::abs(a[i] - b[i]) > 1e-12) differ.insert(i / width);
  }
  return differ;
}

std::set<int> ids(const mjModel& model, mjtObj type,
                  const std::vector<std::string>& names) {
  std::set<int> out;
  for (const std::string& name : names) {
    const int id = mj_name2id(&model, type, name.c_str());
    EXPECT_GE(id, 0) << name;
    out.insert(id);
  }
  return out;
}

// AIRL's disabled ant on antgoal: the back legs' thighs and ankles half as
// long, their feet moved in to match, their four motors' gear 1; every
// other value as antgoal.xml's. A task of antgoal's base.
TEST(Models, TheDisabledAntDiffersOnlyInItsBackLegs) {
  const ModelPtr ant = load_model(test::model_path("antgoal.xml"));
  const ModelPtr disabled =
      load_model(test::model_path("antgoal_disabled.xml"));
  const mjModel& a = *ant;
  const mjModel& d = *disabled;
  ASSERT_EQ(d.nq, a.nq);
  ASSERT_EQ(d.nv, a.nv);
  ASSERT_EQ(d.nu, a.nu);
  ASSERT_EQ(d.nbody, a.nbody);
  ASSERT_EQ(d.ngeom, a.ngeom);
  ASSERT_EQ(d.njnt, a.njnt);
  EXPECT_EQ(d.nuserdata, a.nuserdata);
  const std::set<int> legs = ids(d, mjOBJ_GEOM,
                                 {"back_leg_geom", "third_ankle_geom",
                                  "rightback_leg_geom", "fourth_ankle_geom"});
  EXPECT_EQ(rows_that_differ(d.geom_size, a.geom_size, a.ngeom, 3), legs);
  EXPECT_EQ(rows_that_differ(d.geom_pos, a.geom_pos, a.ngeom, 3), legs);
  for (int g : legs) {
    EXPECT_NEAR(d.geom_size[3 * g + 1], a.geom_size[3 * g + 1] / 2, 1e-12);
    EXPECT_EQ(d.geom_size[3 * g], a.geom_size[3 * g]);  // the radius
  }
  const std::set<int> feet =
      ids(d, mjOBJ_BODY, {"back_left_foot", "back_right_foot"});
  EXPECT_EQ(rows_that_differ(d.body_pos, a.body_pos, a.nbody, 3), feet);
  // Shorter capsules weigh less (inertia from the geoms).
  std::set<int> lighter = ids(d, mjOBJ_BODY, {"aux_3", "aux_4"});
  lighter.insert(feet.begin(), feet.end());
  EXPECT_EQ(rows_that_differ(d.body_mass, a.body_mass, a.nbody, 1), lighter);
  const std::set<int> weak =
      ids(d, mjOBJ_ACTUATOR,
          {"hip_3_motor", "ankle_3_motor", "hip_4_motor", "ankle_4_motor"});
  EXPECT_EQ(rows_that_differ(d.actuator_gear, a.actuator_gear, a.nu, 6), weak);
  for (int u : weak) EXPECT_EQ(d.actuator_gear[6 * u], 1.0);
  // Everything else is antgoal.xml's: with those rows put back (and the
  // lighter bodies' inertia) it is the same model.
  const std::unique_ptr<mjModel, void (*)(mjModel*)> restored(
      mj_copyModel(nullptr, &d), mj_deleteModel);
  const auto put_back = [](mjtNum* to, const mjtNum* from,
                           const std::set<int>& rows, int width) {
    for (int r : rows) {
      std::copy(from + width * r, from + width * (r + 1), to + width * r);
    }
  };
  put_back(restored->geom_size, a.geom_size, legs, 3);
  put_back(restored->geom_pos, a.geom_pos, legs, 3);
  put_back(restored->body_pos, a.body_pos, feet, 3);
  put_back(restored->body_mass, a.body_mass, lighter, 1);
  put_back(restored->body_inertia, a.body_inertia, lighter, 3);
  put_back(restored->body_ipos, a.body_ipos, lighter, 3);
  put_back(restored->body_iquat, a.body_iquat, lighter, 4);
  put_back(restored->actuator_gear, a.actuator_gear, weak, 6);
  expect_same_model(*restored, a);
  const std::unique_ptr<Task> task = make_task("antgoal_disabled");
  EXPECT_EQ(task->model_file(), "antgoal_disabled.xml");
  EXPECT_EQ(task->base_task(), "antgoal");
  EXPECT_EQ(task->observation_size(d),
            make_task("antgoal")->observation_size(a));
  EXPECT_TRUE(same_base_task("antgoal", "antgoal_disabled"));
}

TEST(Models, JointVariablesCarryTheWholeQpos) {
  // Hopper: one variable per scalar joint, under the joint's name.
  const ModelPtr hopper = load_model(test::model_path("hopper.xml"));
  const std::vector<JointVariable> scalar = joint_variables(*hopper);
  ASSERT_EQ(static_cast<int>(scalar.size()), hopper->nq);
  EXPECT_EQ(scalar[0].name, "rootx");

  // The ant: its free joint as MoveIt's seven floating-joint variables.
  const ModelPtr ant = load_model(test::model_path("ant.xml"));
  const std::vector<JointVariable> variables = joint_variables(*ant);
  ASSERT_EQ(static_cast<int>(variables.size()), ant->nq);
  const std::vector<std::string> root = {
      "root/trans_x", "root/trans_y", "root/trans_z", "root/rot_x",
      "root/rot_y",   "root/rot_z",   "root/rot_w"};
  const std::vector<int> qpos = {0, 1, 2, 4, 5, 6, 3};  // MuJoCo: w, x, y, z
  const std::vector<int> dofs = {0, 1, 2, 3, 4, 5, -1};
  for (size_t i = 0; i < root.size(); ++i) {
    EXPECT_EQ(variables[i].name, root[i]);
    EXPECT_EQ(variables[i].qpos_address, qpos[i]) << root[i];
    EXPECT_EQ(variables[i].dof_address, dofs[i]) << root[i];
  }
  std::vector<int> covered(ant->nq, 0);
  for (const JointVariable& v : variables) ++covered[v.qpos_address];
  EXPECT_EQ(covered, std::vector<int>(ant->nq, 1));

  // By name, in any order, back into qpos; what is missing is named.
  std::vector<double> state(ant->nq), positions;
  std::vector<std::string> names;
  for (int i = 0; i < ant->nq; ++i) state[i] = 0.1 * i + 0.05;
  for (auto v = variables.rbegin(); v != variables.rend(); ++v) {
    names.push_back(v->name);
    positions.push_back(state[v->qpos_address]);
  }
  std::vector<double> rebuilt(ant->nq, -1.0);
  EXPECT_TRUE(
      set_joint_positions(*ant, names, positions, rebuilt.data()).empty());
  EXPECT_EQ(rebuilt, state);
  names.pop_back();  // the first variable, root/trans_x
  positions.pop_back();
  EXPECT_EQ(set_joint_positions(*ant, names, positions, rebuilt.data()),
            std::vector<std::string>{"root/trans_x"});
  positions.pop_back();
  EXPECT_THROW(set_joint_positions(*ant, names, positions, rebuilt.data()),
               std::invalid_argument);
}

}  // namespace
}  // namespace hairl
