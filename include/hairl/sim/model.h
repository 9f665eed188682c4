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

// One position of sensor_msgs/JointState. A hinge or slide joint is one,
// under its own name; a free joint is seven and a ball joint four, named as
// MoveIt names a floating joint's variables (JOINT/trans_x, trans_y,
// trans_z, rot_x, rot_y, rot_z, rot_w), so joint states carry the whole
// qpos. qpos and dof addresses differ as soon as a model has a free or ball
// joint, so both are kept; dof_address is -1 for rot_w, which has no
// velocity of its own (rot_x..z carry the angular velocity's components).
struct JointVariable {
  std::string name;
  int qpos_address;
  int dof_address;
};
std::vector<JointVariable> joint_variables(const mjModel& model);

// Writes joint-state positions into qpos (model.nq values) by name; names
// the model lacks are ignored. Returns the model's variables the message
// did not carry (their qpos is left as it was).
std::vector<std::string> set_joint_positions(
    const mjModel& model, const std::vector<std::string>& names,
    const std::vector<double>& positions, double* qpos);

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
