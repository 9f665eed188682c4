// Pictures of a simulation with MuJoCo's own renderer in an OSMesa context:
// no window, no display.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hairl {

struct RenderSettings {
  int width = 640;
  int height = 480;
  // track: follows the robot from the side; top: the whole scene from
  // above; otherwise the name of a camera of the model.
  std::string camera = "track";
};

// What a frame says: the running option (the robot's colour; -1: the
// model's colours) and the overlay's lines.
struct FrameLabel {
  int option = -1;
  std::string text;  // top left, one line per '\n'
};

class OffscreenRenderer {
 public:
  // Throws std::runtime_error naming what failed (no OSMesa context, a size
  // out of range, an unknown camera, listing the model's).
  OffscreenRenderer(const mjModel& model, const RenderSettings& settings);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Draws `data` (its kinematics computed, as after mj_forward or a step):
  // RGB bytes, width x height, the top row first.
  const std::vector<uint8_t>& render(const mjData& data,
                                     const FrameLabel& label);

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hairl
