// The scene a viewer draws: every visible geom, posed, the robot marked.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_helpers.h"
#include "hairl/sim/env.h"
#include "hairl/sim/model.h"
#include "hairl/sim/scene.h"

namespace hairl {
namespace {

double distance(const std::array<double, 3>& a,
                const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) +
                   (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(SceneParts, HopperIsAFloorAndCapsulesWithTheirCaps) {
  const test::TaskFixture f = test::load_task("hopper");
  Env env(f.model, f.task, 0);
  env.reset(0);
  const mjModel& m = env.model();
  const std::vector<ScenePart> parts = scene_parts(m, env.data());
  int capsules = 0, others = 0;
  for (int g = 0; g < m.ngeom; ++g) {
    (m.geom_type[g] == mjGEOM_CAPSULE ? capsules : others) += 1;
  }
  ASSERT_EQ(parts.size(), static_cast<size_t>(3 * capsules + others));
  // The floor: a flat box, not the robot; everything else is the robot.
  EXPECT_EQ(parts[0].shape, PartShape::kBox);
  EXPECT_FALSE(parts[0].robot);
  EXPECT_LT(parts[0].scale[2], 0.01);
  for (size_t i = 1; i < parts.size(); ++i) EXPECT_TRUE(parts[i].robot) << i;
  // The torso capsule (geom 1): its caps half its length from its centre,
  // a radius's diameter wide, and the capsule upright at reset.
  const double radius = m.geom_size[3 * 1], half = m.geom_size[3 * 1 + 1];
  const ScenePart& body = parts[1];
  EXPECT_EQ(body.shape, PartShape::kCylinder);
  EXPECT_DOUBLE_EQ(body.scale[0], 2 * radius);
  EXPECT_DOUBLE_EQ(body.scale[2], 2 * half);
  for (int cap : {2, 3}) {
    EXPECT_EQ(parts[cap].shape, PartShape::kSphere);
    EXPECT_NEAR(distance(parts[cap].position, body.position), half, 1e-9);
  }
  EXPECT_NEAR(std::abs(parts[2].position[2] - parts[3].position[2]), 2 * half,
              0.05);
  EXPECT_EQ(robot_body(m), 1);
}

TEST(SceneParts, AntPushsWallsAndBlockAreNotTheRobot) {
  const test::TaskFixture f = test::load_task("antpush");
  Env env(f.model, f.task, 0);
  env.reset(0);
  const mjModel& m = env.model();
  const std::vector<ScenePart> parts = scene_parts(m, env.data());
  int boxes = 0, robot = 0;
  for (const ScenePart& p : parts) {
    if (p.shape == PartShape::kBox && !p.robot) ++boxes;
    robot += p.robot;
  }
  int box_geoms = 0;
  for (int g = 0; g < m.ngeom; ++g) box_geoms += m.geom_type[g] == mjGEOM_BOX;
  // Walls and the block are boxes off the robot (with the floor).
  EXPECT_EQ(boxes, box_geoms + 1);
  EXPECT_GT(robot, 0);
  // The ant's torso is the robot's root; the text goes above it.
  const int torso = robot_body(m);
  ASSERT_GT(torso, 0);
  EXPECT_GT(m.body_dofnum[torso], 0);
  // A box's scale is its full size, at its pose.
  for (int g = 0, i = 0; g < m.ngeom; ++g) {
    if (m.geom_type[g] != mjGEOM_BOX) {
      i += m.geom_type[g] == mjGEOM_CAPSULE ? 3 : 1;
      continue;
    }
    EXPECT_DOUBLE_EQ(parts[i].scale[0], 2 * m.geom_size[3 * g]) << g;
    EXPECT_DOUBLE_EQ(parts[i].position[0], env.data().geom_xpos[3 * g]) << g;
    ++i;
  }
}

}  // namespace
}  // namespace hairl
