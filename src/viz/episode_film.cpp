#include "hairl/viz/episode_film.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <utility>

#include "hairl/viz/video_writer.h"

namespace hairl {

void EpisodeFilm::add(int episode, const mjModel& model, const mjData& data,
                      int option, double reward) {
  const std::vector<Snapshot>& steps = steps_.at(episode);
  const double so_far =
      steps.empty() ? 0.0 : steps.back().episode_return + reward;
  add(episode, std::vector<double>(data.qpos, data.qpos + model.nq), option,
      so_far);
}

void EpisodeFilm::add(int episode, std::vector<double> qpos, int option,
                      double episode_return) {
  steps_.at(episode).push_back({std::move(qpos), option, episode_return});
}

int EpisodeFilm::write(const mjModel& model, double control_period,
                       const RenderSettings& settings, const std::string& mp4,
                       const std::string& frames_dir) const {
  const int skip = std::max(
      1, static_cast<int>(std::ceil(1.0 / (control_period * kMaxFps))));
  OffscreenRenderer renderer(model, settings);
  // A dead ffmpeg is an error VideoWriter reports, not a kill.
  std::signal(SIGPIPE, SIG_IGN);
  VideoWriter video(mp4, settings.width, settings.height,
                    1.0 / (control_period * skip), frames_dir);
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(&model),
                                                  mj_deleteData);
  for (size_t e = 0; e < steps_.size(); ++e) {
    for (size_t t = 0; t < steps_[e].size(); t += skip) {
      const Snapshot& s = steps_[e][t];
      std::copy(s.qpos.begin(), s.qpos.end(), data->qpos);
      mj_forward(&model, data.get());
      const std::string text =
          (s.option >= 0 ? "option " + std::to_string(s.option) + "\n"
                         : std::string()) +
          "episode " + std::to_string(e) + "  step " + std::to_string(t) +
          "\nreturn " + std::to_string(std::lround(s.episode_return));
      video.add(renderer.render(*data, {s.option, text}));
    }
  }
  video.close();
  return video.frames();
}

}  // namespace hairl
