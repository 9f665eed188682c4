#include "hairl/sim/model.h"

#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "hairl/core/text.h"

namespace hairl {

ModelPtr load_model(const std::string& path) {
  char error[1024] = "";
  const bool binary = ends_with(path, ".mjb");
  mjModel* model =
      binary ? mj_loadModel(path.c_str(), nullptr)
             : mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (model == nullptr) {
    throw std::runtime_error("cannot load MuJoCo model '" + path + "': " +
                             (error[0] ? error : "not a readable model file"));
  }
  return ModelPtr(
      model, [](const mjModel* m) { mj_deleteModel(const_cast<mjModel*>(m)); });
}

std::vector<JointVariable> joint_variables(const mjModel& model) {
  std::vector<JointVariable> variables;
  for (int j = 0; j < model.njnt; ++j) {
    const char* given = mj_id2name(&model, mjOBJ_JOINT, j);
    const std::string name = given ? given : "joint" + std::to_string(j);
    const int qpos = model.jnt_qposadr[j], dof = model.jnt_dofadr[j];
    switch (model.jnt_type[j]) {
      case mjJNT_HINGE:
      case mjJNT_SLIDE:
        variables.push_back({name, qpos, dof});
        break;
      case mjJNT_FREE:
        for (int i = 0; i < 3; ++i) {
          variables.push_back({name + "/trans_" + "xyz"[i], qpos + i, dof + i});
        }
        // MuJoCo's quaternion is (w, x, y, z), after the position.
        for (int i = 0; i < 3; ++i) {
          variables.push_back(
              {name + "/rot_" + "xyz"[i], qpos + 4 + i, dof + 3 + i});
        }
        variables.push_back({name + "/rot_w", qpos + 3, -1});
        break;
      case mjJNT_BALL:
        for (int i = 0; i < 3; ++i) {
          variables.push_back(
              {name + "/rot_" + "xyz"[i], qpos + 1 + i, dof + i});
        }
        variables.push_back({name + "/rot_w", qpos, -1});
        break;
    }
  }
  return variables;
}

std::vector<std::string> set_joint_positions(
    const mjModel& model, const std::vector<std::string>& names,
    const std::vector<double>& positions, double* qpos) {
  if (names.size() != positions.size()) {
    throw std::invalid_argument(
        "joint state has " + std::to_string(names.size()) + " names and " +
        std::to_string(positions.size()) + " positions; expected one each");
  }
  std::unordered_map<std::string, double> given;
  for (size_t i = 0; i < names.size(); ++i) given[names[i]] = positions[i];
  std::vector<std::string> missing;
  for (const JointVariable& v : joint_variables(model)) {
    const auto found = given.find(v.name);
    if (found == given.end()) {
      missing.push_back(v.name);
    } else {
      qpos[v.qpos_address] = found->second;
    }
  }
  return missing;
}

std::string body_name(const mjModel& model, int id) {
  const char* name = mj_id2name(&model, mjOBJ_BODY, id);
  return name ? name : "body" + std::to_string(id);
}

std::vector<std::string> actuator_names(const mjModel& model) {
  std::vector<std::string> names;
  for (int i = 0; i < model.nu; ++i) {
    const char* name = mj_id2name(&model, mjOBJ_ACTUATOR, i);
    names.push_back(name ? name : "actuator" + std::to_string(i));
  }
  return names;
}

ControlRange control_range(const mjModel& model) {
  ControlRange range;
  range.low.setConstant(model.nu, -INFINITY);
  range.high.setConstant(model.nu, INFINITY);
  for (int i = 0; i < model.nu; ++i) {
    if (model.actuator_ctrllimited[i]) {
      range.low[i] = model.actuator_ctrlrange[2 * i];
      range.high[i] = model.actuator_ctrlrange[2 * i + 1];
    }
  }
  return range;
}

PoseReader::PoseReader(ModelPtr model)
    : model_(std::move(model)), scratch_(mj_makeData(model_.get())) {
  if (scratch_ == nullptr) throw std::runtime_error("mj_makeData failed");
}

PoseReader::~PoseReader() { mj_deleteData(scratch_); }

const mjData& PoseReader::read(const mjData& state) {
  mju_copy(scratch_->qpos, state.qpos, model_->nq);
  mj_kinematics(model_.get(), scratch_);
  return *scratch_;
}

}  // namespace hairl
