// The Task interface: what turns a MuJoCo model into an RL environment.
//
// A task is stateless: it reads the simulation and says what the agent sees,
// what it earns and when the episode ends. A new robot is one Task subclass in
// src/sim/tasks/ plus one model in models/, registered in make_task().
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "hairl/core/random.h"

namespace hairl {

struct StepOutcome {
  double reward = 0.0;
  bool terminated = false;
  bool success = false;  // the task's goal was reached (AntPush's room)
};

class Task {
 public:
  virtual ~Task() = default;

  virtual std::string name() const = 0;
  // The task whose observations, actions and reward this one shares under
  // other dynamics: a variant's model differs from its base task's in a
  // few parameters (hopper_heavy_torso: "hopper"); the task's own name for
  // the others. Policies, learned rewards and demos move between a task and
  // its variants.
  virtual std::string base_task() const { return name(); }
  // File name of the task's model in the package's models/ folder.
  virtual std::string model_file() const = 0;
  // Physics steps per environment step.
  virtual int frame_skip() const = 0;
  // Steps after which an episode is truncated (a time limit, not a failure).
  virtual int horizon() const { return 1000; }
  // Whether the task has a goal whose reaching outcome() reports
  // (StepOutcome::success), so that a success rate means something.
  virtual bool has_goal() const { return false; }
  // Tasks made of sub-tasks in a fixed order (AntPush's stages): how many
  // (0: none), and the one an observation is in, given the previous step's
  // (outside 0..stages()-1 at an episode's start). The ground truth a
  // policy's options are scored against (EpisodeStats::option_agreement).
  virtual int stages() const { return 0; }
  virtual int stage(const double* /*observation*/, int /*previous*/) const {
    return -1;
  }
  // Whether cfrc_ext must be computed after the physics steps.
  virtual bool needs_contact_forces() const { return false; }

  // Throws std::invalid_argument when the model cannot serve this task
  // (wrong number of joints or actuators, missing bodies).
  virtual void check_model(const mjModel& model) const = 0;
  virtual int observation_size(const mjModel& model) const = 0;

  // Turns the model's initial state (already in `data`) into a random start.
  virtual void randomize_initial_state(const mjModel& model, mjData& data,
                                       Rng& rng) const = 0;
  virtual void observe(const mjModel& model, const mjData& data,
                       double* observation) const = 0;
  // The quantity the reward measures progress of, read before the physics
  // steps and passed back to outcome() (for locomotion, the x position).
  virtual double progress(const mjModel& model, const mjData& data) const = 0;
  // What a task must remember within an episode (AntPush's sub-goal and
  // step count) it keeps in the model's userdata, which is part of mjData:
  // outcome() may update it, and an Env's saved state holds it.
  virtual StepOutcome outcome(const mjModel& model, mjData& data,
                              double progress_before, const double* action,
                              double dt) const = 0;
};

struct TaskOptions {
  // Ant: append clip(cfrc_ext, -1, 1) to the observation and charge its cost.
  bool contact_forces = false;
};

// The synthetic option task's scripted expert: the action for
// `observation` under sub-behaviour `option` (0: push right, 1: push left),
// switching at the rail's ends; returns the sub-behaviour it followed.
int patrol_expert_action(const double* observation, int option, double* action);

// AntGoal's observation: the ant's state (qpos[0:15], qvel[0:14]) in its
// own heading frame and the offset to `goal` (x, y) in that frame, its
// length clipped to 5 m.
constexpr int kAntGoalFeatures = 29;
void ant_goal_features(const double* qpos, const double* qvel,
                       const double* goal, double* features);

// AntPush's composed expert's high level: the stage (0 walk left, 1 walk
// up, 2 push the block right, 3 walk to the goal) for an AntPush
// observation, never going back from `previous_stage` (any value outside
// 0..3, such as the initial option, means none); and the waypoint (x, y)
// the stage's AntGoal skill walks to from `observation`. Throws
// std::invalid_argument for a stage outside 0..3.
constexpr int kAntPushStages = 4;
int antpush_stage(const double* observation, int previous_stage);
void antpush_waypoint(int stage, const double* observation, double* waypoint);

// The tasks this package knows, by name ("ant", "antgoal", "antpush",
// "hopper", "patrol", "walker2d").
// Throws std::invalid_argument naming the known tasks for any other name.
std::unique_ptr<Task> make_task(const std::string& name,
                                const TaskOptions& options = {});
std::vector<std::string> task_names();
// Whether tasks `a` and `b` share their observations, actions and reward:
// one is the other, or both are variants of one base task. Throws
// std::invalid_argument for an unknown name.
bool same_base_task(const std::string& a, const std::string& b);
// "hopper (11 observations, 3 actions)": what a checkpoint, a reward or
// demos are for, in the messages that refuse a misfit.
std::string task_with_sizes(const std::string& task, int observations,
                            int actions);

}  // namespace hairl
