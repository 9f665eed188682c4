// AntGoal: AntPush's ant alone on the floor, rewarded for walking to a
// sequence of goals: the goal-directed locomotion skill that AntPush's
// composed expert steers through the maze. The observation is the ant's
// state in its own heading frame and the goal's offset in that frame
// (ant_goal_features), so one skill serves every heading.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "maze_ant.h"
#include "tasks.h"

namespace hairl {

namespace {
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
// The disabled ant's torso walks 0.13 lower (the expert's median z 0.40
// against 0.53; at 0.38 its first percentile, 0.387, ended episodes by
// posture, not by a fall): AntPush's own bound.
constexpr double kDisabledMinHeight = 0.3;
constexpr double kGoalClip = 5.0;  // the observed offset's largest length
constexpr double kTwoPi = 6.283185307179586;
constexpr int kIndexSlot = 0;  // userdata: goal index, then the goals

const double* current_goal(const mjData& data) {
  return data.userdata + 1 + 2 * static_cast<int>(data.userdata[kIndexSlot]);
}

class AntGoal : public Task {
 public:
  // A variant named `name` runs models/NAME.xml, its torso upright above
  // `min_height`.
  explicit AntGoal(std::string name = "antgoal", double min_height = kMinHeight)
      : name_(std::move(name)), min_height_(min_height) {}
  std::string name() const override { return name_; }
  std::string base_task() const override { return "antgoal"; }
  std::string model_file() const override { return name_ + ".xml"; }
  int frame_skip() const override { return 5; }
  int horizon() const override { return 500; }

  void check_model(const mjModel& model) const override {
    if (model.nq != 15 || model.nv != 14 || model.nu != 8 ||
        model.jnt_type[0] != mjJNT_FREE || model.nuserdata < 1 + 2 * kGoals) {
      throw std::invalid_argument(
          name_ +
          " needs the ant (a free joint first, nq = 15, nv = 14, "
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

  void randomize_initial_state(const mjModel&, mjData& data,
                               Rng& rng) const override {
    maze_ant::randomize(data, rng);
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
    return maze_ant::planar_distance(data.qpos, current_goal(data));
  }

  StepOutcome outcome(const mjModel&, mjData& data, double distance_before,
                      const double* action, double dt) const override {
    const double distance =
        maze_ant::planar_distance(data.qpos, current_goal(data));
    StepOutcome outcome;
    outcome.reward = (distance_before - distance) / dt + kHealthyReward -
                     kControlCost * maze_ant::action_squared(action);
    if (distance < kReachRadius && data.userdata[kIndexSlot] < kGoals - 1) {
      data.userdata[kIndexSlot] += 1;
    }
    outcome.terminated = !maze_ant::upright(data, min_height_, kMaxHeight);
    return outcome;
  }

 private:
  std::string name_;
  double min_height_;
};
}  // namespace

void ant_goal_features(const double* qpos, const double* qvel,
                       const double* goal, double* features) {
  // The torso's orientation (w, x, y, z), normalised (the reset's noise
  // leaves it off the unit sphere), and its heading (yaw).
  double q[4];
  mju_copy4(q, qpos + 3);
  mju_normalize4(q);
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double yaw =
      std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double hc = std::cos(0.5 * yaw), hs = std::sin(0.5 * yaw);
  // The orientation without its heading, conj(q_yaw) * q, on the half of
  // the sphere with w >= 0: q and -q are one orientation, and which one
  // MuJoCo holds depends on how far the ant has turned in all.
  double tilt[4] = {hc * w + hs * z, hc * x + hs * y, hc * y - hs * x,
                    hc * z - hs * w};
  if (tilt[0] < 0) {
    for (double& v : tilt) v = -v;
  }
  *features++ = qpos[2];
  features = std::copy(tilt, tilt + 4, features);
  features = std::copy(qpos + 7, qpos + 15, features);
  // The free joint's linear velocity is in the world frame; its angular
  // velocity is already in the torso's.
  *features++ = c * qvel[0] + s * qvel[1];
  *features++ = -s * qvel[0] + c * qvel[1];
  features = std::copy(qvel + 2, qvel + 14, features);
  double dx = goal[0] - qpos[0], dy = goal[1] - qpos[1];
  const double length = std::sqrt(dx * dx + dy * dy);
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

std::unique_ptr<Task> make_antgoal_disabled(const TaskOptions&) {
  return std::make_unique<AntGoal>("antgoal_disabled", kDisabledMinHeight);
}

}  // namespace hairl
