#include "hairl/sim/scene.h"

#include <algorithm>

namespace hairl {
namespace {

// Root bodies whose tree holds an actuated joint: the robot, not the
// floor, walls or a movable block.
std::vector<bool> actuated_roots(const mjModel& model) {
  std::vector<bool> actuated(model.nbody, false);
  for (int a = 0; a < model.nu; ++a) {
    if (model.actuator_trntype[a] != mjTRN_JOINT) continue;
    const int body = model.jnt_bodyid[model.actuator_trnid[2 * a]];
    actuated[model.body_rootid[body]] = true;
  }
  return actuated;
}

}  // namespace

std::vector<bool> robot_geoms(const mjModel& model) {
  const std::vector<bool> actuated = actuated_roots(model);
  std::vector<bool> robot(model.ngeom);
  for (int g = 0; g < model.ngeom; ++g) {
    robot[g] = actuated[model.body_rootid[model.geom_bodyid[g]]];
  }
  return robot;
}

int robot_body(const mjModel& model) {
  const std::vector<bool> actuated = actuated_roots(model);
  for (int b = 1; b < model.nbody; ++b) {
    if (actuated[model.body_rootid[b]]) return b;
  }
  return 0;
}

std::vector<ScenePart> scene_parts(const mjModel& model, const mjData& data) {
  const std::vector<bool> robot = robot_geoms(model);
  std::vector<ScenePart> parts;
  for (int g = 0; g < model.ngeom; ++g) {
    const float* rgba = model.geom_rgba + 4 * g;
    if (rgba[3] == 0.0f) continue;  // invisible (collision only)
    const mjtNum* size = model.geom_size + 3 * g;
    const mjtNum* pos = data.geom_xpos + 3 * g;
    const mjtNum* mat = data.geom_xmat + 9 * g;
    ScenePart part;
    part.position = {pos[0], pos[1], pos[2]};
    mjtNum quat[4];
    mju_mat2Quat(quat, mat);
    part.orientation = {quat[0], quat[1], quat[2], quat[3]};
    std::copy_n(rgba, 4, part.rgba.begin());
    part.robot = robot[g];
    switch (model.geom_type[g]) {
      case mjGEOM_PLANE: {
        auto side = [](mjtNum half) {
          return half > 0 ? 2 * half : kUnboundedPlaneSize;
        };
        part.shape = PartShape::kBox;
        part.scale = {side(size[0]), side(size[1]), 0.001};
        break;
      }
      case mjGEOM_BOX:
        part.shape = PartShape::kBox;
        part.scale = {2 * size[0], 2 * size[1], 2 * size[2]};
        break;
      case mjGEOM_SPHERE:
        part.shape = PartShape::kSphere;
        part.scale = {2 * size[0], 2 * size[0], 2 * size[0]};
        break;
      case mjGEOM_ELLIPSOID:
        part.shape = PartShape::kSphere;
        part.scale = {2 * size[0], 2 * size[1], 2 * size[2]};
        break;
      case mjGEOM_CYLINDER:
        part.shape = PartShape::kCylinder;
        part.scale = {2 * size[0], 2 * size[0], 2 * size[1]};
        break;
      case mjGEOM_CAPSULE: {
        part.shape = PartShape::kCylinder;
        part.scale = {2 * size[0], 2 * size[0], 2 * size[1]};
        parts.push_back(part);
        // The end caps, half the length along the local z (mat's column 2).
        for (const double end : {-1.0, 1.0}) {
          ScenePart cap = part;
          cap.shape = PartShape::kSphere;
          cap.scale = {2 * size[0], 2 * size[0], 2 * size[0]};
          for (int i = 0; i < 3; ++i) {
            cap.position[i] = pos[i] + end * size[1] * mat[3 * i + 2];
          }
          parts.push_back(cap);
        }
        continue;
      }
      default: {  // height field, mesh: the bounding sphere
        const double d = 2 * model.geom_rbound[g];
        part.shape = PartShape::kSphere;
        part.scale = {d, d, d};
        break;
      }
    }
    parts.push_back(part);
  }
  return parts;
}

}  // namespace hairl
