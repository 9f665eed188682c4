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
#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "arguments.h"
#include "hairl/rl/evaluation.h"
#include "hairl/sim/model.h"
#include "hairl/sim/task.h"
#include "hairl/viz/offscreen_renderer.h"
#include "hairl/viz/video_writer.h"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: hairl_render POLICY.pt OUT.mp4 [--episodes N] "
               "[--seed N] [--sampled | --sampled-options] [--size WxH] "
               "[--camera track|top|NAME] [--frames DIR] [--models DIR]\n");
  return 2;
}

// What a frame needs of a step: the pose, the option, the return so far.
struct Snapshot {
  std::vector<double> qpos;
  int option;
  double episode_return;
};

// Videos at most this many frames per second: faster tasks skip steps.
constexpr double kMaxFps = 50.0;

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string policy = argv[1], mp4 = argv[2];
  int64_t episodes = 1;
  uint64_t seed = 0;
  hairl::ActMode mode = hairl::ActMode::kDeterministic;
  hairl::RenderSettings render;
  std::string frames, models = HAIRL_MODEL_DIR;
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
        frames = value;
      } else if (flag == "--models") {
        models = value;
      } else {
        std::fprintf(stderr, "unknown option %s\n", flag.c_str());
        return usage();
      }
    }
    std::vector<std::vector<Snapshot>> steps(episodes);
    const hairl::CheckpointEvaluation evaluation = hairl::evaluate_checkpoint(
        policy, models, episodes, seed, mode, false,
        [&steps](int e, const hairl::Env& env, int option, double reward) {
          const mjData& d = env.data();
          const double so_far =
              steps[e].empty() ? 0.0 : steps[e].back().episode_return + reward;
          steps[e].push_back(
              {std::vector<double>(d.qpos, d.qpos + env.model().nq), option,
               so_far});
        });
    const std::string task = evaluation.episodes.task;
    const hairl::ModelPtr model =
        hairl::load_model(models + "/" + hairl::make_task(task)->model_file());
    const int skip = std::max(
        1, static_cast<int>(
               std::ceil(1.0 / (evaluation.control_period * kMaxFps))));
    const double fps = 1.0 / (evaluation.control_period * skip);
    hairl::OffscreenRenderer renderer(*model, render);
    std::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg is an error, not a kill
    hairl::VideoWriter video(mp4, render.width, render.height, fps, frames);
    mjData* data = mj_makeData(model.get());
    for (int64_t e = 0; e < episodes; ++e) {
      for (size_t t = 0; t < steps[e].size(); t += skip) {
        const Snapshot& s = steps[e][t];
        std::copy(s.qpos.begin(), s.qpos.end(), data->qpos);
        mj_forward(model.get(), data);
        const std::string text =
            (s.option >= 0 ? "option " + std::to_string(s.option) + "\n"
                           : std::string()) +
            "episode " + std::to_string(e) + "  step " + std::to_string(t) +
            "\nreturn " + std::to_string(std::lround(s.episode_return));
        video.add(renderer.render(*data, {s.option, text}));
      }
    }
    mj_deleteData(data);
    video.close();
    std::printf(
        "%d frames (%dx%d, %.1f fps) of %lld %s episode(s) of %s in %s: %.1f "
        "+- %.1f\n",
        video.frames(), render.width, render.height, fps,
        static_cast<long long>(episodes), hairl::act_mode_name(mode),
        policy.c_str(), mp4.c_str(), evaluation.stats.mean(),
        evaluation.stats.std());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hairl_render: %s\n", e.what());
    return 1;
  }
  return 0;
}
