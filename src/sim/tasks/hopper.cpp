// gym Hopper-v3: a one-legged robot that must hop forward without falling.
#include <cmath>

#include "planar_walker.h"
#include "tasks.h"

namespace hairl {

namespace {
class Hopper : public PlanarWalker {
 public:
  // A variant named `name` runs models/NAME.xml.
  explicit Hopper(const std::string& name = "hopper")
      : PlanarWalker(name, 6, 3) {}
  std::string base_task() const override { return "hopper"; }

 protected:
  bool healthy(const mjModel& model, const mjData& data) const override {
    const double height = data.qpos[1];
    const double angle = data.qpos[2];
    // Every joint position but x and z, and every velocity, within +-100.
    for (int i = 2; i < model.nq; ++i) {
      if (!(std::abs(data.qpos[i]) < 100.0)) return false;
    }
    for (int i = 0; i < model.nv; ++i) {
      if (!(std::abs(data.qvel[i]) < 100.0)) return false;
    }
    return height > 0.7 && std::abs(angle) < 0.2;
  }
};
}  // namespace

std::unique_ptr<Task> make_hopper(const TaskOptions&) {
  return std::make_unique<Hopper>();
}

std::unique_ptr<Task> make_hopper_heavy_torso(const TaskOptions&) {
  return std::make_unique<Hopper>("hopper_heavy_torso");
}

}  // namespace hairl
