// gym Ant-v3: a four-legged robot that must run forward in x.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tasks.h"

namespace hairl {

namespace {
constexpr double kPositionNoise = 0.1;  // uniform half-width on qpos
constexpr double kVelocityNoise = 0.1;  // normal standard deviation on qvel
constexpr double kHealthyReward = 1.0;
constexpr double kControlCost = 0.5;
constexpr double kContactCost = 5e-4;
constexpr double kContactClip = 1.0;
constexpr double kMinHeight = 0.2;
constexpr double kMaxHeight = 1.0;

class Ant : public Task {
 public:
  explicit Ant(bool contact_forces) : contact_forces_(contact_forces) {}

  std::string name() const override { return "ant"; }
  std::string model_file() const override { return "ant.xml"; }
  int frame_skip() const override { return 5; }
  bool needs_contact_forces() const override { return contact_forces_; }

  void check_model(const mjModel& model) const override {
    if (model.nq != 15 || model.nv != 14 || model.nu != 8 ||
        model.jnt_type[0] != mjJNT_FREE) {
      throw std::invalid_argument(
          "ant needs a model whose first joint is free, with nq = 15, nv = 14 "
          "and nu = 8; this model has nq = " +
          std::to_string(model.nq) + ", nv = " + std::to_string(model.nv) +
          ", nu = " + std::to_string(model.nu));
    }
  }

  int observation_size(const mjModel& model) const override {
    return model.nq - 2 + model.nv + (contact_forces_ ? 6 * model.nbody : 0);
  }

  void randomize_initial_state(const mjModel& model, mjData& data,
                               Rng& rng) const override {
    for (int i = 0; i < model.nq; ++i) {
      data.qpos[i] += rng.uniform(-kPositionNoise, kPositionNoise);
    }
    for (int i = 0; i < model.nv; ++i) {
      data.qvel[i] += rng.normal(0.0, kVelocityNoise);
    }
  }

  void observe(const mjModel& model, const mjData& data,
               double* observation) const override {
    observation = std::copy(data.qpos + 2, data.qpos + model.nq, observation);
    observation = std::copy(data.qvel, data.qvel + model.nv, observation);
    if (contact_forces_) {
      for (int i = 0; i < 6 * model.nbody; ++i) {
        observation[i] =
            std::clamp(data.cfrc_ext[i], -kContactClip, kContactClip);
      }
    }
  }

  // gym reads the torso's body position (xpos), as left by the last physics
  // step, not qpos: the same quantity one sub-step earlier.
  double progress(const mjModel&, const mjData& data) const override {
    return data.xpos[3 * kTorso];
  }

  StepOutcome outcome(const mjModel& model, mjData& data,
                      double progress_before, const double* action,
                      double dt) const override {
    double control = 0.0;
    for (int i = 0; i < model.nu; ++i) control += action[i] * action[i];
    double contact = 0.0;
    if (contact_forces_) {
      for (int i = 0; i < 6 * model.nbody; ++i) {
        const double f =
            std::clamp(data.cfrc_ext[i], -kContactClip, kContactClip);
        contact += f * f;
      }
    }
    StepOutcome outcome;
    outcome.reward = (data.xpos[3 * kTorso] - progress_before) / dt +
                     kHealthyReward - kControlCost * control -
                     kContactCost * contact;
    bool finite = true;
    for (int i = 0; i < model.nq; ++i) finite &= std::isfinite(data.qpos[i]);
    for (int i = 0; i < model.nv; ++i) finite &= std::isfinite(data.qvel[i]);
    const double height = data.qpos[2];
    outcome.terminated =
        !(finite && height >= kMinHeight && height <= kMaxHeight);
    return outcome;
  }

 private:
  static constexpr int kTorso = 1;  // body id of the torso
  bool contact_forces_;
};
}  // namespace

std::unique_ptr<Task> make_ant(const TaskOptions& options) {
  return std::make_unique<Ant>(options.contact_forces);
}

}  // namespace hairl
