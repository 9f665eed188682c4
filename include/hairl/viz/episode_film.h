// Episodes filmed in order: their poses, options and returns gathered step
// by step (evaluate_policy's observer sees episodes side by side), then
// rendered one after another into an MP4.
#pragma once

#include <string>
#include <vector>

#include "hairl/sim/model.h"
#include "hairl/viz/offscreen_renderer.h"

namespace hairl {

class EpisodeFilm {
 public:
  explicit EpisodeFilm(int episodes) : steps_(episodes) {}

  // After a reset (option -1, reward 0) or a step of `episode`.
  void add(int episode, const mjModel& model, const mjData& data, int option,
           double reward);
  // A recorded pose: model.nq positions and the return up to it.
  void add(int episode, std::vector<double> qpos, int option,
           double episode_return);

  // Renders every episode into `mp4` (and frames_dir/frame_NNNNN.png when
  // given) at most kMaxFps frames a second, skipping steps of faster tasks;
  // returns the number of frames. Throws std::runtime_error naming what
  // failed.
  int write(const mjModel& model, double control_period,
            const RenderSettings& settings, const std::string& mp4,
            const std::string& frames_dir = "") const;

  static constexpr double kMaxFps = 50.0;

 private:
  struct Snapshot {
    std::vector<double> qpos;
    int option;
    double episode_return;
  };
  std::vector<std::vector<Snapshot>> steps_;
};

}  // namespace hairl
