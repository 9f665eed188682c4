#include "planar_walker.h"

#include <algorithm>
#include <stdexcept>

namespace hairl {

namespace {
constexpr double kResetNoise = 5e-3;
constexpr double kVelocityClip = 10.0;
constexpr double kHealthyReward = 1.0;
constexpr double kControlCost = 1e-3;
}  // namespace

void PlanarWalker::check_model(const mjModel& model) const {
  if (model.nq != joints_ || model.nv != joints_ || model.nu != actuators_) {
    throw std::invalid_argument(
        name_ + " needs a model with nq = nv = " + std::to_string(joints_) +
        " and nu = " + std::to_string(actuators_) + "; this model has nq = " +
        std::to_string(model.nq) + ", nv = " + std::to_string(model.nv) +
        ", nu = " + std::to_string(model.nu));
  }
}

int PlanarWalker::observation_size(const mjModel& model) const {
  return model.nq - 1 + model.nv;
}

void PlanarWalker::randomize_initial_state(const mjModel& model, mjData& data,
                                           Rng& rng) const {
  for (int i = 0; i < model.nq; ++i) {
    data.qpos[i] += rng.uniform(-kResetNoise, kResetNoise);
  }
  for (int i = 0; i < model.nv; ++i) {
    data.qvel[i] += rng.uniform(-kResetNoise, kResetNoise);
  }
}

void PlanarWalker::observe(const mjModel& model, const mjData& data,
                           double* observation) const {
  // x is left out so that the policy cannot depend on where the robot is.
  observation = std::copy(data.qpos + 1, data.qpos + model.nq, observation);
  for (int i = 0; i < model.nv; ++i) {
    observation[i] = std::clamp(data.qvel[i], -kVelocityClip, kVelocityClip);
  }
}

StepOutcome PlanarWalker::outcome(const mjModel& model, mjData& data,
                                  double progress_before, const double* action,
                                  double dt) const {
  double control_cost = 0.0;
  for (int i = 0; i < model.nu; ++i) control_cost += action[i] * action[i];
  StepOutcome outcome;
  outcome.reward = (data.qpos[0] - progress_before) / dt + kHealthyReward -
                   kControlCost * control_cost;
  outcome.terminated = !healthy(model, data);
  return outcome;
}

}  // namespace hairl
