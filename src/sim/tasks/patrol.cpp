// Patrol: a point mass on a rail that should keep moving. The synthetic
// option task: observation x alone, reward |v| - 0.1 a^2, 200 steps, no
// termination. Its scripted expert (patrol_expert_action) pushes right until
// x >= 1, then left until x <= -1, and so on: two sub-behaviours whose
// switches are known. The observation does not tell them apart (at any x
// the expert goes either way), so no single Gaussian policy explains the
// demos and the options an E-step finds can be checked against the truth.
#include <cmath>
#include <stdexcept>

#include "tasks.h"

namespace hairl {

namespace {
class Patrol : public Task {
 public:
  std::string name() const override { return "patrol"; }
  std::string model_file() const override { return "patrol.xml"; }
  int frame_skip() const override { return 2; }
  int horizon() const override { return 200; }
  void check_model(const mjModel& model) const override {
    if (model.nq != 1 || model.nv != 1 || model.nu != 1) {
      throw std::invalid_argument(
          "patrol needs a model with one slide joint and one actuator");
    }
  }
  int observation_size(const mjModel&) const override { return 1; }
  void randomize_initial_state(const mjModel&, mjData& data,
                               Rng& rng) const override {
    data.qpos[0] = rng.uniform(-0.5, 0.5);
    data.qvel[0] = rng.uniform(-0.1, 0.1);
  }
  void observe(const mjModel&, const mjData& data,
               double* observation) const override {
    observation[0] = data.qpos[0];
  }
  double progress(const mjModel&, const mjData&) const override { return 0; }
  StepOutcome outcome(const mjModel&, mjData& data, double,
                      const double* action, double) const override {
    return {std::abs(data.qvel[0]) - 0.1 * action[0] * action[0], false};
  }
};
}  // namespace

std::unique_ptr<Task> make_patrol(const TaskOptions&) {
  return std::make_unique<Patrol>();
}

int patrol_expert_action(const double* observation, int option,
                         double* action) {
  const double x = observation[0];
  if (option == 0 && x >= 1.0) option = 1;
  if (option == 1 && x <= -1.0) option = 0;
  action[0] = option == 0 ? 0.8 : -0.8;
  return option;
}

}  // namespace hairl
