// hairl_render: a policy's episodes or a demonstration bag's as a video,
// without a display (MuJoCo's renderer in an OSMesa context, Debian's
// ffmpeg).
//
//   hairl_render POLICY.pt OUT.mp4 [--episodes N] [--seed N]
//                [--sampled | --sampled-options] [--size WxH]
//                [--camera track|top|NAME] [--frames DIR] [--models DIR]
//   hairl_render DEMOS.bag OUT.mp4 [--episodes N] [--size WxH]
//                [--camera track|top|NAME] [--frames DIR] [--models DIR]
//
// A policy's episodes are hairl_evaluate's (same seeds, same modes); a
// bag's are the first N it recorded, from its joint_states. One after the
// other, the robot takes its option's colour and the overlay says the
// option, the step and the return so far. --frames also writes each frame
// as a PNG into DIR.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "arguments.h"
#include "hairl/core/text.h"
#include "hairl/rl/evaluation.h"
#include "hairl/ros/bag_poses.h"
#include "hairl/sim/model.h"
#include "hairl/sim/task.h"
#include "hairl/viz/episode_film.h"

namespace {

constexpr char kUsage[] =
    "usage: hairl_render POLICY.pt OUT.mp4 [--episodes N] "
    "[--seed N] [--sampled | --sampled-options] [--size WxH] "
    "[--camera track|top|NAME] [--frames DIR] [--models DIR]\n"
    "       hairl_render DEMOS.bag OUT.mp4 [--episodes N] "
    "[--size WxH] [--camera track|top|NAME] [--frames DIR] "
    "[--models DIR]\n";
int usage() { return hairl::refuse_with_usage(kUsage); }

// The bag's first `episodes` episodes, their poses set by joint-state name.
hairl::EpisodeFilm bag_film(const hairl::BagPoses& poses, const mjModel& model,
                            const std::string& bag) {
  hairl::EpisodeFilm film(static_cast<int>(poses.episodes.size()));
  for (size_t e = 0; e < poses.episodes.size(); ++e) {
    for (const hairl::BagPose& pose : poses.episodes[e].poses) {
      std::vector<double> qpos(model.qpos0, model.qpos0 + model.nq);
      const std::vector<std::string> missing = hairl::set_joint_positions(
          model, pose.names, pose.positions, qpos.data());
      if (!missing.empty()) {
        std::string names;
        for (const std::string& n : missing) names += " " + n;
        throw std::runtime_error(
            "bag '" + bag + "': its joint_states lack" + names + " of the " +
            poses.task +
            " model, so the robot's pose is not known (a bag recorded before "
            "sim_node published free joints: record it again)");
      }
      film.add(static_cast<int>(e), std::move(qpos), pose.option,
               pose.episode_return);
    }
  }
  return film;
}

}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) {
    return hairl::show_usage(kUsage);
  }
  if (argc < 3) return usage();
  const std::string source = argv[1], mp4 = argv[2];
  const bool from_bag = hairl::ends_with(source, ".bag");
  int64_t episodes = 1;
  uint64_t seed = 0;
  hairl::ActMode mode = hairl::ActMode::kDeterministic;
  hairl::RenderSettings render;
  std::string frames_dir, models = HAIRL_MODEL_DIR;
  try {
    for (int i = 3; i < argc; ++i) {
      const std::string flag = argv[i];
      if (from_bag && (flag == "--seed" || flag == "--sampled" ||
                       flag == "--sampled-options")) {
        throw std::invalid_argument(flag +
                                    " is for a policy's episodes; a bag's "
                                    "are what it recorded");
      }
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
    if (from_bag) {
      const hairl::BagPoses poses =
          hairl::read_bag_poses(source, static_cast<int>(episodes));
      const hairl::ModelPtr model = hairl::load_model(
          models + "/" + hairl::make_task(poses.task)->model_file());
      const int frames =
          bag_film(poses, *model, source)
              .write(*model, poses.period, render, mp4, frames_dir);
      std::printf("%d frames (%dx%d) of %zu episode(s) of %s in %s\n", frames,
                  render.width, render.height, poses.episodes.size(),
                  source.c_str(), mp4.c_str());
      return 0;
    }
    hairl::EpisodeFilm film(static_cast<int>(episodes));
    const hairl::CheckpointEvaluation evaluation = hairl::evaluate_checkpoint(
        source, models, episodes, seed, mode, false,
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
        hairl::act_mode_name(mode), source.c_str(), mp4.c_str(),
        evaluation.stats.mean(), evaluation.stats.std());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hairl_render: %s\n", e.what());
    return 1;
  }
  return 0;
}
