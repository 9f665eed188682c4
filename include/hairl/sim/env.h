// One environment: a Task on its own mjData, stepped with frame skip.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hairl/core/random.h"
#include "hairl/sim/model.h"
#include "hairl/sim/task.h"

namespace hairl {

struct EnvStep {
  double reward = 0.0;
  bool terminated = false;  // the task ended the episode: no bootstrap
  bool truncated = false;   // the time limit ended it: bootstrap from here
  bool success = false;     // the task's goal was reached at this step
  bool done() const { return terminated || truncated; }
};

// Everything that decides how an Env goes on, so that a checkpointed run
// resumes bit for bit: the whole mjData buffer (warm starts and the
// positions tasks read included), the random stream and the counters.
struct EnvState {
  std::string rng;
  std::vector<unsigned char> data;  // mjData's buffer
  double time = 0.0;
  int step = 0;
  uint64_t episode = 0, total_steps = 0;
  EnvStep last;
  Eigen::VectorXd observation;
};

class Env {
 public:
  // The model is shared (a batch of Envs uses one); the task must accept it
  // (Task::check_model). `seed` fixes every episode this Env will run.
  Env(ModelPtr model, std::shared_ptr<const Task> task, uint64_t seed);
  ~Env();
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  // Starts a new episode and returns its first observation.
  const Eigen::VectorXd& reset();
  // The same, after reseeding: reset(s) always gives the same episode start.
  const Eigen::VectorXd& reset(uint64_t seed);

  // Applies `action` for frame_skip physics steps. Throws
  // std::invalid_argument for an action of the wrong length or with a
  // non-finite value, and std::logic_error when the episode has ended;
  // either way the simulation is left untouched.
  EnvStep step(const Eigen::Ref<const Eigen::VectorXd>& action);

  // Throws std::invalid_argument naming what is wrong with `action`.
  void check_action(const Eigen::Ref<const Eigen::VectorXd>& action) const;

  const Eigen::VectorXd& observation() const { return observation_; }
  int observation_size() const { return static_cast<int>(observation_.size()); }
  int action_size() const { return model_->nu; }
  // Seconds of simulated time per environment step.
  double dt() const { return dt_; }
  int step_index() const { return step_; }
  // Episodes started so far, including the current one (0 before reset()).
  uint64_t episode() const { return episode_; }
  // Environment steps over all episodes: a clock that never goes back.
  uint64_t total_steps() const { return total_steps_; }
  bool episode_done() const { return last_.done(); }
  const EnvStep& last_step() const { return last_; }

  EnvState state() const;
  // Throws std::invalid_argument when `state` is not from an Env of this
  // model and task.
  void check_state(const EnvState& state) const;
  // check_state, then restores: a refused state leaves the Env as it was.
  void set_state(const EnvState& state);

  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }
  const Task& task() const { return *task_; }

 private:
  ModelPtr model_;
  std::shared_ptr<const Task> task_;
  mjData* data_ = nullptr;
  Rng rng_;
  double dt_ = 0.0;
  Eigen::VectorXd observation_;
  int step_ = 0;
  uint64_t episode_ = 0;
  uint64_t total_steps_ = 0;
  EnvStep last_;
};

}  // namespace hairl
