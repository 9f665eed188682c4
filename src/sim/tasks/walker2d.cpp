// gym Walker2d-v3: a two-legged planar robot that must walk forward upright.
#include "planar_walker.h"
#include "tasks.h"

namespace hairl {

namespace {
class Walker2d : public PlanarWalker {
 public:
  Walker2d() : PlanarWalker("walker2d", 9, 6) {}

 protected:
  bool healthy(const mjModel&, const mjData& data) const override {
    const double height = data.qpos[1];
    const double angle = data.qpos[2];
    return height > 0.8 && height < 2.0 && angle > -1.0 && angle < 1.0;
  }
};
}  // namespace

std::unique_ptr<Task> make_walker2d(const TaskOptions&) {
  return std::make_unique<Walker2d>();
}

}  // namespace hairl
