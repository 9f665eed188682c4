// trainer_node: the learning side of hairl on ROS. It records
// demonstrations from a running system (~record_demos), runs one learning
// run at a time in a background thread (~train, ~stop, progress on
// ~progress) and evaluates checkpoints (~evaluate). Recording lives in
// hairl::DemoRecording and learning in hairl::Trainer; this file only
// translates.
#include <hairl/Evaluate.h>
#include <hairl/GetInfo.h>
#include <hairl/RecordDemos.h>
#include <hairl/RecordProgress.h>
#include <hairl/Train.h>
#include <hairl/TrainProgress.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

#include "hairl/il/run_start.h"
#include "hairl/il/run_summary.h"
#include "hairl/il/trainer.h"
#include "hairl/ros/demo_bag.h"
#include "hairl/ros/demo_recording.h"
#include "hairl/ros/launch_end.h"
#include "hairl/ros/params.h"
#include "hairl/sim/model.h"
#include "hairl/sim/task.h"
#include "hairl/viz/episode_film.h"
#include "rollout_workers.h"

namespace {

std::string models_dir() { return ros::package::getPath("hairl") + "/models"; }

// The settings a run starts from: the node's parameters, then the request.
// The node's parameters: what a ~train request leaves empty.
struct RunDefaults {
  std::string task, algo;
  std::vector<std::string> demos;
  std::string reward;
  int64_t seed = 0;
  int iterations = 0;
};

class Training {
 public:
  // Throws std::invalid_argument naming a bad parameter.
  Training(ros::NodeHandle& pnh) : pnh_(pnh) {
    config_path_ = hairl::param<std::string>(
        pnh, "config", ros::package::getPath("hairl") + "/config/hairl.yaml");
    defaults_.task = hairl::param<std::string>(pnh, "task", "");
    defaults_.algo = hairl::param<std::string>(pnh, "algo", "");
    defaults_.seed = hairl::param(pnh, "seed", 0);
    if (defaults_.seed < 0) {
      throw std::invalid_argument("~seed is " + std::to_string(defaults_.seed) +
                                  "; expected a non-negative integer");
    }
    defaults_.iterations = hairl::param(pnh, "iterations", 0);
    if (defaults_.iterations < 0) {
      throw std::invalid_argument(
          "~iterations is " + std::to_string(defaults_.iterations) +
          "; expected a positive integer (0: the config's)");
    }
    // A list of bags, or one string of them separated by spaces.
    if (pnh.hasParam("demos") && !pnh.getParam("demos", defaults_.demos)) {
      defaults_.demos = split(hairl::param<std::string>(pnh, "demos", ""));
    }
    defaults_.reward = hairl::param<std::string>(pnh, "reward", "");
    output_root_ = hairl::param<std::string>(pnh, "output_root", "hairl_runs");
    eval_episodes_ = hairl::param(pnh, "eval_episodes", 0);
    if (eval_episodes_ < 0 || eval_episodes_ > hairl::kMaxEvaluationEpisodes) {
      throw std::invalid_argument(
          "~eval_episodes is " + std::to_string(eval_episodes_) +
          "; expected 1 to " + std::to_string(hairl::kMaxEvaluationEpisodes) +
          " (0: the config's final_episodes)");
    }
    exit_when_done_ = hairl::param(pnh, "exit_when_done", false);
    final_video_ = hairl::param(pnh, "final_video", false);
    const double worker_timeout = hairl::param(pnh, "worker_timeout", 60.0);
    if (!(worker_timeout > 0)) {
      throw std::invalid_argument(
          "~worker_timeout is " + std::to_string(worker_timeout) +
          "; expected the seconds a rollout may take on the workers (> 0)");
    }
    workers_ = std::make_unique<hairl::RosSliceDispatcher>(worker_timeout);
    // Latched: `rostopic echo -n1 ~progress` after a run gets its end.
    progress_pub_ =
        pnh.advertise<hairl::TrainProgress>("progress", 100, /*latch=*/true);
    train_srv_ = pnh.advertiseService("train", &Training::on_train, this);
    stop_srv_ = pnh.advertiseService("stop", &Training::on_stop, this);
    evaluate_srv_ =
        pnh.advertiseService("evaluate", &Training::on_evaluate, this);
  }

  ~Training() {
    stop_ = true;
    if (worker_.joinable()) worker_.join();
  }

  // ~autostart / ~resume: a run from the parameters alone.
  void autostart() {
    const bool autostart = hairl::param(pnh_, "autostart", false);
    const std::string resume = hairl::param<std::string>(pnh_, "resume", "");
    if (!autostart && resume.empty()) return;
    const std::string output = hairl::param<std::string>(pnh_, "output", "");
    hairl::Train srv;
    srv.request.seed = -1;
    srv.request.output = resume.empty() ? output : resume;
    srv.request.resume = !resume.empty();
    on_train(srv.request, srv.response);
    if (!srv.response.success) {
      ROS_ERROR("trainer_node: %s", srv.response.message.c_str());
      failed_ = true;
      if (exit_when_done_) finish();
    }
  }

  // Whether the last run (or the autostart) failed: the node's exit status.
  bool failed() const { return failed_; }

 private:
  // exit_when_done: ends the node and, under roslaunch, the launch (a clean
  // end without roslaunch's "REQUIRED process has died").
  static void finish() {
    hairl::end_launch();
    ros::shutdown();
  }

  static std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> parts;
    std::istringstream in(text);
    for (std::string part; in >> part;) parts.push_back(part);
    return parts;
  }

  bool on_train(hairl::Train::Request& req, hairl::Train::Response& res) {
    res.success = false;
    if (req.seed < -1 || req.iterations < 0) {
      res.message = "seed is " + std::to_string(req.seed) + " and iterations " +
                    std::to_string(req.iterations) +
                    "; expected a seed >= 0 (-1: ~seed) and iterations > 0 "
                    "(0: ~iterations)";
      return true;
    }
    if (running_) {
      res.message = "a run is going (" + run_id_ +
                    "); wait for it to finish or call ~stop first";
      return true;
    }
    if (worker_.joinable()) worker_.join();
    hairl::RunRequest run;
    run.config_file = config_path_;
    run.task = req.task.empty() ? defaults_.task : req.task;
    run.algo = req.algo.empty() ? defaults_.algo : req.algo;
    // ~reward is for the algos that train on a learned reward, ~demos for
    // the others (a request's own fields are taken as given and checked).
    bool on_reward = false;
    try {
      on_reward = !run.algo.empty() && hairl::algorithm(run.algo).imitation ==
                                           hairl::Imitation::kNone;
    } catch (const std::invalid_argument&) {
      // start_run names the unknown algo.
    }
    run.reward = !req.reward.empty() ? req.reward
                 : on_reward         ? defaults_.reward
                                     : std::string();
    run.demos = !req.demos.empty() ? req.demos
                : on_reward        ? std::vector<std::string>()
                                   : defaults_.demos;
    run.seed = static_cast<uint64_t>(req.seed >= 0 ? req.seed : defaults_.seed);
    const int iterations =
        req.iterations > 0 ? req.iterations : defaults_.iterations;
    if (iterations > 0) run.iterations = iterations;
    run.output = req.output;
    run.output_root = output_root_;
    run.resume = req.resume;
    run.models = models_dir();
    std::unique_ptr<hairl::Trainer> trainer;
    std::string description;
    try {
      hairl::StartedRun started = hairl::start_run(run);
      for (const auto& w : started.warnings) {
        ROS_WARN("trainer_node: %s", w.c_str());
      }
      trainer = std::move(started.trainer);
      description = std::move(started.description);
    } catch (const std::exception& e) {
      res.message = e.what();
      return true;
    }
    trainer->set_slice_dispatcher(workers_.get());
    run_id_ = trainer->files().folder;
    last_policy_ = trainer->files().policy;
    res.success = true;
    res.run_id = run_id_;
    res.message = description + "; progress on ~progress";
    ROS_INFO("trainer_node: %s", res.message.c_str());
    stop_ = false;
    running_ = true;
    worker_ = std::thread(&Training::work, this, std::move(trainer));
    return true;
  }

  void work(std::unique_ptr<hairl::Trainer> trainer) {
    hairl::TrainerProgress last;
    bool success = false;
    std::string message;
    try {
      hairl::run_training(
          *trainer, stop_, [this, &last](const hairl::TrainerProgress& p) {
            last = p;
            publish(p, false, true, "");
            // The console follows the evaluations.
            if (p.evaluated) {
              ROS_INFO("trainer_node: %s", hairl::progress_line(p).c_str());
            }
          });
      if (trainer->done()) {
        message = hairl::run_summary(
            *trainer, trainer->report(eval_episodes_ > 0
                                          ? eval_episodes_
                                          : trainer->config().final_episodes));
        if (final_video_) {
          const std::string video = trainer->files().folder + "/final.mp4";
          try {
            evaluate(trainer->files().policy, 1, trainer->config().seed,
                     hairl::ActMode::kDeterministic, "", video);
            message += "\n  video      " + video;
          } catch (const std::exception& e) {
            message += "\n  (no video: " + std::string(e.what()) + ")";
          }
        }
      } else {
        message = "stopped at iteration " +
                  std::to_string(trainer->iteration()) +
                  " after saving; resume with ~train {output: '" + run_id_ +
                  "', resume: true} or roslaunch hairl train.launch "
                  "resume:=" +
                  run_id_;
      }
      success = true;
      ROS_INFO("trainer_node: %s", message.c_str());
    } catch (const std::exception& e) {
      message = std::string("the run failed: ") + e.what();
      ROS_ERROR("trainer_node: %s", message.c_str());
    }
    publish(last, true, success, message);
    failed_ = !success;
    running_ = false;
    if (exit_when_done_) finish();
  }

  void publish(const hairl::TrainerProgress& p, bool done, bool success,
               const std::string& message) {
    hairl::TrainProgress m;
    m.header.stamp = ros::Time::now();
    m.run_id = run_id_;
#define HAIRL_SET_FIELD(name, type, member, csv, doc) m.name = p.member;
    HAIRL_PROGRESS_RECORD(HAIRL_SET_FIELD)
#undef HAIRL_SET_FIELD
    m.done = done;
    m.success = success;
    m.message = message;
    progress_pub_.publish(m);
  }

  bool on_stop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    res.success = running_;
    res.message = running_ ? "stopping " + run_id_ +
                                 " after its current iteration and a "
                                 "checkpoint; ~progress reports done"
                           : "no run is going";
    stop_ = true;
    return true;
  }

  // Evaluates a checkpoint; with `bag`, writes the episodes there as demos,
  // with `video`, films them (hairl_render's film, 640x480, tracking).
  hairl::CheckpointEvaluation evaluate(const std::string& path,
                                       int64_t episodes, uint64_t seed,
                                       hairl::ActMode mode,
                                       const std::string& bag,
                                       const std::string& video) const {
    hairl::EpisodeFilm film(video.empty() ? 0 : static_cast<int>(episodes));
    hairl::EpisodeObserver film_it;
    if (!video.empty()) {
      film_it = [&film](int e, const hairl::Env& env, int option,
                        double reward) {
        film.add(e, env.model(), env.data(), option, reward);
      };
    }
    const hairl::CheckpointEvaluation evaluation = hairl::evaluate_checkpoint(
        path, models_dir(), episodes, seed, mode, !bag.empty(), film_it);
    if (!bag.empty()) {
      hairl::write_demo_bag(bag, evaluation.episodes, evaluation.control_period,
                            "evaluation of " + path);
    }
    if (!video.empty()) {
      const hairl::ModelPtr model = hairl::load_model(
          models_dir() + "/" +
          hairl::make_task(evaluation.episodes.task)->model_file());
      film.write(*model, evaluation.control_period, {}, video);
    }
    return evaluation;
  }

  bool on_evaluate(hairl::Evaluate::Request& req,
                   hairl::Evaluate::Response& res) {
    res.success = false;
    const std::string path =
        req.checkpoint.empty() ? last_policy_ : req.checkpoint;
    if (path.empty()) {
      res.message = "no checkpoint given and no run yet to take policy.pt from";
      return true;
    }
    const int64_t episodes = req.episodes == 0 ? 10 : req.episodes;
    const uint64_t seed =
        static_cast<uint64_t>(req.seed >= 0 ? req.seed : defaults_.seed);
    const hairl::ActMode mode = !req.deterministic ? hairl::ActMode::kSampled
                                : req.sample_options
                                    ? hairl::ActMode::kSampledOptions
                                    : hairl::ActMode::kDeterministic;
    try {
      const hairl::CheckpointEvaluation evaluation =
          evaluate(path, episodes, seed, mode, req.bag, req.video);
      const hairl::EpisodeStats& stats = evaluation.stats;
      res.mean = stats.mean();
      res.std = stats.std();
      res.min = stats.min();
      res.max = stats.max();
      res.returns = stats.returns;
      res.lengths = stats.lengths;
      res.success = true;
      char text[256];
      std::snprintf(text, sizeof(text),
                    "%lld %s episodes of %s: %.1f +- %.1f (min %.1f, max %.1f)",
                    static_cast<long long>(episodes),
                    hairl::act_mode_name(mode), path.c_str(), res.mean, res.std,
                    res.min, res.max);
      res.message = text;
      if (!req.bag.empty()) res.message += "; episodes in " + req.bag;
      if (!req.video.empty()) res.message += "; video " + req.video;
    } catch (const std::exception& e) {
      res.message = e.what();
    }
    return true;
  }

  ros::NodeHandle pnh_;
  std::string config_path_, output_root_;
  RunDefaults defaults_;
  int eval_episodes_ = 0;  // 0: the config's final_episodes
  bool exit_when_done_ = false;
  std::atomic<bool> running_{false}, stop_{false}, failed_{false};
  std::string run_id_, last_policy_;
  bool final_video_ = false;
  std::thread worker_;
  std::unique_ptr<hairl::RosSliceDispatcher> workers_;  // rollout workers
  ros::Publisher progress_pub_;
  ros::ServiceServer train_srv_, stop_srv_, evaluate_srv_;
};

class TrainerNode {
 public:
  TrainerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh) {
    sim_ = hairl::param<std::string>(pnh, "sim", "/sim_node");
    progress_pub_ = pnh.advertise<hairl::RecordProgress>("record_progress", 10);
    record_srv_ = pnh.advertiseService("record_demos",
                                       &TrainerNode::on_record_demos, this);
    // Closes a recording once its episodes are in, outside the callbacks
    // that feed it.
    timer_ =
        nh.createWallTimer(ros::WallDuration(0.05), &TrainerNode::check, this);
  }

 private:
  bool on_record_demos(hairl::RecordDemos::Request& req,
                       hairl::RecordDemos::Response& res) {
    res.success = false;
    if (recording_) {
      res.message = "a recording to " + recording_->path() + " is running (" +
                    std::to_string(recording_->episodes()) + " of " +
                    std::to_string(recording_->wanted()) +
                    " episodes); wait for it to finish";
      return true;
    }
    if (req.bag.empty() || req.episodes == 0) {
      res.message = "expected a bag path and at least 1 episode";
      return true;
    }
    hairl::GetInfo info;
    if (!ros::service::call(sim_ + "/get_info", info)) {
      res.message = "no simulator answers " + sim_ + "/get_info";
      return true;
    }
    const hairl::DemoInfo demo = hairl::demo_info(info.response, req.source);
    try {
      recording_ = std::make_unique<hairl::DemoRecording>(
          req.bag, demo, static_cast<int>(req.episodes));
    } catch (const std::exception& e) {
      res.message = e.what();
      return true;
    }
    subs_ = hairl::subscribe_recording(nh_, *recording_,
                                       [this] { publish_progress(false, ""); });
    res.success = true;
    res.message = "recording " + std::to_string(req.episodes) + " " +
                  demo.task + " episodes to " + req.bag +
                  "; progress on ~record_progress";
    ROS_INFO("trainer_node: %s", res.message.c_str());
    return true;
  }

  void check(const ros::WallTimerEvent&) {
    if (!recording_ || !recording_->done()) return;
    subs_.clear();
    std::string message;
    try {
      recording_->close();
      message = std::to_string(recording_->episodes()) + " episodes, " +
                std::to_string(recording_->steps()) + " steps in " +
                recording_->path();
    } catch (const std::exception& e) {
      message = e.what();
    }
    publish_progress(true, message);
    ROS_INFO("trainer_node: record_demos done: %s", message.c_str());
    recording_.reset();
  }

  void publish_progress(bool done, const std::string& message) {
    hairl::RecordProgress p;
    p.header.stamp = ros::Time::now();
    p.bag = recording_->path();
    p.episodes = recording_->episodes();
    p.wanted = recording_->wanted();
    p.steps = recording_->steps();
    p.done = done;
    p.message = message;
    progress_pub_.publish(p);
  }

  ros::NodeHandle nh_;
  std::string sim_;
  std::unique_ptr<hairl::DemoRecording> recording_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher progress_pub_;
  ros::ServiceServer record_srv_;
  ros::WallTimer timer_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "trainer_node");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<TrainerNode> node;
  std::unique_ptr<Training> training;
  try {
    node = std::make_unique<TrainerNode>(nh, pnh);
    training = std::make_unique<Training>(pnh);
    training->autostart();
  } catch (const std::exception& e) {
    ROS_FATAL("trainer_node cannot start: %s", e.what());
    if (pnh.param("exit_when_done", false)) hairl::end_launch();
    return 1;
  }
  ros::spin();
  return training->failed() ? 1 : 0;
}
