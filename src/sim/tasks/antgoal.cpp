// AntGoal: AntPush's ant alone on the floor, rewarded for walking to a
// sequence of goals: the goal-directed locomotion skill that AntPush's
// composed expert steers through the maze. The observation is the ant's
// state in its own heading frame and the goal's offset in that frame
// (ant_goal_features), so one skill serves every heading.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tasks.h"

namespace hairl {

namespace {
constexpr double kPositionNoise = 0.1;            // uniform half-width on qpos
constexpr double kVelocityNoise = 0.1;            // normal deviation on qvel
constexpr int kGoals = 40;                        // drawn at reset, in userdata
constexpr double kGoalMin = 1.5, kGoalMax = 8.0;  // from the previous one
constexpr double kReachRadius = 1.0;              // then the next goal
constexpr double kHealthyReward = 0.5;
constexpr double kControlCost = 0.05;  // AntPush's 5e-3 per 0.1 s step
// Narrower than AntPush's (0.3, 1.0): a skill trained at AntPush's own
// bounds learned a bouncing gait that touched both (torso z 0.34 to 0.99
// over 20 evaluation episodes at 3 M steps) and ended a third of AntPush's
// episodes by a jump or a fall; these leave it a margin there.
constexpr double kMinHeight = 0.38, kMaxHeight = 0.9;
constexpr double kGoalClip = 5.0;  // the observed offset's largest length
constexpr double kTwoPi = 6.283185307179586;
constexpr int kIndexSlot = 0;  // userdata: goal index, then the goals

const double* current_goal(const mjData& data) {
  return data.userdata + 1 + 2 * static_cast<int>(data.userdata[kIndexSlot]);
}

double distance_to(const double* xy, const double* goal) {
  return std::hypot(xy[0] - goal[0], xy[1] - goal[1]);
}

class AntGoal : public Task {
 public:
  std::string name() const override { return "antgoal"; }
  std::string model_file() const override { return "antgoal.xml"; }
  int frame_skip() const override { return 5; }
  int horizon() const override { return 500; }

  void check_model(const mjModel& model) const override {
    if (model.nq != 15 || model.nv != 14 || model.nu != 8 ||
        model.jnt_type[0] != mjJNT_FREE || model.nuserdata < 1 + 2 * kGoals) {
      throw std::invalid_argument(
          "antgoal needs the ant (a free joint first, nq = 15, nv = 14, "
          "nu = 8) and nuserdata >= " +
          std::to_string(1 + 2 * kGoals) + "; this model has nq = " +
          std::to_string(model.nq) + ", nv = " + std::to_string(model.nv) +
          ", nu = " + std::to_string(model.nu) +
          ", nuserdata = " + std::to_string(model.nuserdata));
    }
  }

  int observation_size(const mjModel&) const override {
    return kAntGoalFeatures;
  }

  void randomize_initial_state(const mjModel& model, mjData& data,
                               Rng& rng) const override {
    for (int i = 0; i < model.nq; ++i) {
      data.qpos[i] += rng.uniform(-kPositionNoise, kPositionNoise);
    }
    for (int i = 0; i < model.nv; ++i) {
      data.qvel[i] += rng.normal(0.0, kVelocityNoise);
    }
    data.userdata[kIndexSlot] = 0;
    double x = data.qpos[0], y = data.qpos[1];
    for (int k = 0; k < kGoals; ++k) {
      const double length = rng.uniform(kGoalMin, kGoalMax);
      const double angle = rng.uniform(0.0, kTwoPi);
      x += length * std::cos(angle);
      y += length * std::sin(angle);
      data.userdata[1 + 2 * k] = x;
      data.userdata[2 + 2 * k] = y;
    }
  }

  void observe(const mjModel&, const mjData& data,
               double* observation) const override {
    ant_goal_features(data.qpos, data.qvel, current_goal(data), observation);
  }

  double progress(const mjModel&, const mjData& data) const override {
    return distance_to(data.qpos, current_goal(data));
  }

  StepOutcome outcome(const mjModel& model, mjData& data,
                      double distance_before, const double* action,
                      double dt) const override {
    const double distance = distance_to(data.qpos, current_goal(data));
    double control = 0.0;
    for (int i = 0; i < model.nu; ++i) control += action[i] * action[i];
    StepOutcome outcome;
    outcome.reward = (distance_before - distance) / dt + kHealthyReward -
                     kControlCost * control;
    if (distance < kReachRadius && data.userdata[kIndexSlot] < kGoals - 1) {
      data.userdata[kIndexSlot] += 1;
    }
    bool finite = true;
    for (int i = 0; i < model.nq; ++i) finite &= std::isfinite(data.qpos[i]);
    for (int i = 0; i < model.nv; ++i) finite &= std::isfinite(data.qvel[i]);
    const double height = data.qpos[2];
    outcome.terminated =
        !finite || height <= kMinHeight || height >= kMaxHeight;
    return outcome;
  }
};
}  // namespace

void ant_goal_features(const double* qpos, const double* qvel,
                       const double* goal, double* features) {
  // The heading: the yaw of the torso's quaternion (w, x, y, z).
  const double w = qpos[3], x = qpos[4], y = qpos[5], z = qpos[6];
  const double yaw =
      std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double hc = std::cos(0.5 * yaw), hs = std::sin(0.5 * yaw);
  *features++ = qpos[2];
  // The orientation without its heading: conj(q_yaw) * q.
  *features++ = hc * w + hs * z;
  *features++ = hc * x + hs * y;
  *features++ = hc * y - hs * x;
  *features++ = hc * z - hs * w;
  features = std::copy(qpos + 7, qpos + 15, features);
  // The free joint's linear velocity is in the world frame; its angular
  // velocity is already in the torso's.
  *features++ = c * qvel[0] + s * qvel[1];
  *features++ = -s * qvel[0] + c * qvel[1];
  features = std::copy(qvel + 2, qvel + 14, features);
  double dx = goal[0] - qpos[0], dy = goal[1] - qpos[1];
  const double length = std::hypot(dx, dy);
  if (length > kGoalClip) {
    dx *= kGoalClip / length;
    dy *= kGoalClip / length;
  }
  *features++ = c * dx + s * dy;
  *features = -s * dx + c * dy;
}

std::unique_ptr<Task> make_antgoal(const TaskOptions&) {
  return std::make_unique<AntGoal>();
}

}  // namespace hairl
