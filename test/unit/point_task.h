// A tiny task for learning tests: a point on a rail, rewarded for staying
// near the origin. Built on the Task interface like any robot.
#pragma once

#include <cmath>

#include "hairl/sim/task.h"
#include "test_helpers.h"

namespace hairl::test {

class PointReach : public Task {
 public:
  std::string name() const override { return "point_reach"; }
  std::string model_file() const override { return "point_mass.xml"; }
  int frame_skip() const override { return 2; }
  int horizon() const override { return 50; }
  void check_model(const mjModel&) const override {}
  int observation_size(const mjModel&) const override { return 2; }
  void randomize_initial_state(const mjModel&, mjData& data,
                               Rng& rng) const override {
    data.qpos[0] = rng.uniform(-1.0, 1.0);
  }
  void observe(const mjModel&, const mjData& data, double* obs) const override {
    obs[0] = data.qpos[0];
    obs[1] = data.qvel[0];
  }
  double progress(const mjModel&, const mjData&) const override { return 0; }
  StepOutcome outcome(const mjModel&, mjData& data, double, const double*,
                      double) const override {
    return {-std::abs(data.qpos[0]), false};
  }
};

inline TaskFixture point_reach() {
  TaskFixture f;
  f.task = std::make_shared<PointReach>();
  f.model = load_model(std::string(HAIRL_TEST_DATA_DIR) + "/point_mass.xml");
  return f;
}

}  // namespace hairl::test
