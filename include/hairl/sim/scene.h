// A model's geoms as a viewer without MuJoCo draws them (RViz's markers):
// boxes, spheres and cylinders in the world frame, a capsule as a cylinder
// and two spheres.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace hairl {

enum class PartShape { kBox, kSphere, kCylinder };

struct ScenePart {
  PartShape shape;
  // Full extents: a box's sides, a sphere's diameters, a cylinder's
  // diameters and height (along its local z).
  std::array<double, 3> scale;
  std::array<double, 3> position;
  std::array<double, 4> orientation;  // quaternion w, x, y, z
  std::array<float, 4> rgba;          // the model's
  bool robot;  // on an actuated body tree (drawn in the option's colour)
};

// An unbounded plane (size 0) is drawn this wide.
inline constexpr double kUnboundedPlaneSize = 40.0;

// The parts of every visible geom, posed as `data`'s geom_xpos and geom_xmat
// say (run mj_kinematics first). Height fields and meshes are drawn as their
// bounding spheres.
std::vector<ScenePart> scene_parts(const mjModel& model, const mjData& data);

// Which geoms are the robot's (on an actuated body tree), by geom id.
std::vector<bool> robot_geoms(const mjModel& model);

// The robot's root body (the first on an actuated tree); 0 (the world) for a
// model without actuators.
int robot_body(const mjModel& model);

}  // namespace hairl
