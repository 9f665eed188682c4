// hairl_render: a policy's episodes as a video, without a display (MuJoCo's
// renderer in an OSMesa context, Debian's ffmpeg).
//
//   hairl_render POLICY.pt OUT.mp4 [--episodes N] [--seed N]
//                [--sampled | --sampled-options] [--size WxH]
//                [--camera track|top|NAME] [--frames DIR] [--models DIR]
//
// The episodes are hairl_evaluate's (same seeds, same modes), one after the
// other; the robot takes its option's colour and the overlay says the
// option, the step and the return so far. --frames also writes each frame
// as a PNG into DIR.
#include <cstdio>
#include <string>
#include <vector>

#include "arguments.h"
#include "hairl/rl/evaluation.h"
#include "hairl/sim/model.h"
#include "hairl/sim/task.h"
#include "hairl/viz/episode_film.h"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: hairl_render POLICY.pt OUT.mp4 [--episodes N] "
               "[--seed N] [--sampled | --sampled-options] [--size WxH] "
               "[--camera track|top|NAME] [--frames DIR] [--models DIR]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string policy = argv[1], mp4 = argv[2];
  int64_t episodes = 1;
  uint64_t seed = 0;
  hairl::ActMode mode = hairl::ActMode::kDeterministic;
  hairl::RenderSettings render;
  std::string frames_dir, models = HAIRL_MODEL_DIR;
  try {
    for (int i = 3; i < argc; ++i) {
      const std::string flag = argv[i];
      if (flag == "--sampled" || flag == "--sampled-options") {
        mode = flag == "--sampled" ? hairl::ActMode::kSampled
                                   : hairl::ActMode::kSampledOptions;
        continue;
      }
      if (i + 1 >= argc) return usage();
      const std::string value = argv[++i];
      if (flag == "--episodes") {
        episodes = hairl::integer_argument(flag, value, 1);
      } else if (flag == "--seed") {
        seed = hairl::integer_argument(flag, value);
      } else if (flag == "--size") {
        const size_t x = value.find('x');
        if (x == std::string::npos) {
          throw std::invalid_argument("--size is '" + value +
                                      "'; expected WIDTHxHEIGHT, e.g. 640x480");
        }
        render.width = hairl::integer_argument(flag, value.substr(0, x), 16);
        render.height = hairl::integer_argument(flag, value.substr(x + 1), 16);
      } else if (flag == "--camera") {
        render.camera = value;
      } else if (flag == "--frames") {
        frames_dir = value;
      } else if (flag == "--models") {
        models = value;
      } else {
        std::fprintf(stderr, "unknown option %s\n", flag.c_str());
        return usage();
      }
    }
    hairl::EpisodeFilm film(static_cast<int>(episodes));
    const hairl::CheckpointEvaluation evaluation = hairl::evaluate_checkpoint(
        policy, models, episodes, seed, mode, false,
        [&film](int e, const hairl::Env& env, int option, double reward) {
          film.add(e, env.model(), env.data(), option, reward);
        });
    const hairl::ModelPtr model = hairl::load_model(
        models + "/" +
        hairl::make_task(evaluation.episodes.task)->model_file());
    const int frames =
        film.write(*model, evaluation.control_period, render, mp4, frames_dir);
    std::printf(
        "%d frames (%dx%d) of %lld %s episode(s) of %s in %s: %.1f +- %.1f\n",
        frames, render.width, render.height, static_cast<long long>(episodes),
        hairl::act_mode_name(mode), policy.c_str(), mp4.c_str(),
        evaluation.stats.mean(), evaluation.stats.std());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hairl_render: %s\n", e.what());
    return 1;
  }
  return 0;
}
