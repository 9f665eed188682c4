// Loading MuJoCo models and naming their parts.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace hairl {

using ModelPtr = std::shared_ptr<const mjModel>;

// Loads an MJCF or MJB file; throws std::runtime_error carrying MuJoCo's
// error text when it does not load.
ModelPtr load_model(const std::string& path);

// A joint with one degree of freedom (hinge or slide): what
// sensor_msgs/JointState can carry. qpos and dof addresses differ as soon as
// a model has a free or ball joint, so both are kept.
struct ScalarJoint {
  std::string name;
  int qpos_address;
  int dof_address;
};
std::vector<ScalarJoint> scalar_joints(const mjModel& model);

// Name of body `id`; unnamed bodies are called "body<id>".
std::string body_name(const mjModel& model, int id);
std::vector<std::string> actuator_names(const mjModel& model);

// Each actuator's control range; +-infinity where it is not limited.
struct ControlRange {
  Eigen::VectorXd low, high;
};
ControlRange control_range(const mjModel& model);

// Body poses that match qpos. After mj_step, mjData's xpos and xquat belong
// to the state before the last integration; this recomputes them for the
// current qpos on a scratch mjData, leaving the simulation untouched.
class PoseReader {
 public:
  explicit PoseReader(ModelPtr model);
  ~PoseReader();
  PoseReader(const PoseReader&) = delete;
  PoseReader& operator=(const PoseReader&) = delete;

  // The scratch data with xpos and xquat computed for state.qpos.
  const mjData& read(const mjData& state);

 private:
  ModelPtr model_;
  mjData* scratch_;
};

}  // namespace hairl
