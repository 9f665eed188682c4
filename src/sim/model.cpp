#include "hairl/sim/model.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace hairl {

ModelPtr load_model(const std::string& path) {
  char error[1024] = "";
  const bool binary =
      path.size() > 4 && path.compare(path.size() - 4, 4, ".mjb") == 0;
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

std::vector<ScalarJoint> scalar_joints(const mjModel& model) {
  std::vector<ScalarJoint> joints;
  for (int j = 0; j < model.njnt; ++j) {
    const int type = model.jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) continue;
    const char* name = mj_id2name(&model, mjOBJ_JOINT, j);
    joints.push_back({name ? name : "joint" + std::to_string(j),
                      model.jnt_qposadr[j], model.jnt_dofadr[j]});
  }
  return joints;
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
