// sim_node: a hairl task environment on ROS.
//
// Lockstep mode steps once per Action message or ~step call; realtime mode
// steps on its own clock at any real-time factor, holding the latest action.
// In lockstep, an Action whose header stamp is set must carry the stamp of
// the current observation (a policy copies the header): stale ones are
// dropped. An unstamped Action (rostopic pub, a joystick) always applies.
// All simulation lives in hairl::Env; this file only translates.
#include <geometry_msgs/TransformStamped.h>
#include <hairl/Action.h>
#include <hairl/GetInfo.h>
#include <hairl/Observation.h>
#include <hairl/Reset.h>
#include <hairl/Step.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/SetBool.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

#include "hairl/ros/params.h"
#include "hairl/ros/scene_markers.h"
#include "hairl/sim/env.h"
#include "hairl/sim/model.h"
#include "hairl/sim/pacer.h"
#include "hairl/sim/scene.h"
#include "hairl/sim/stale_actions.h"
#include "hairl/sim/task.h"

namespace {

// ROS_WARN_THROTTLE counts in ROS time, which stands still in lockstep under
// /use_sim_time (the clock moves only with steps): a refused action right
// after start would never be logged. This one counts in wall time.
class WallThrottle {
 public:
  bool ready() {
    const ros::WallTime now = ros::WallTime::now();
    if (!last_.isZero() && (now - last_).toSec() < kPeriod) return false;
    last_ = now;
    return true;
  }

 private:
  static constexpr double kPeriod = 1.0;  // seconds between warnings
  ros::WallTime last_;
};

enum class Mode { kLockstep, kRealtime };

struct Settings {
  std::string task;
  std::string model_path;
  bool contact_forces = false;
  int seed = 0;
  Mode mode = Mode::kLockstep;
  double real_time_factor = 1.0;
  double publish_rate = 0.0;
  bool auto_reset = true;
  bool publish_tf = true;
  double resend_timeout = 0.5;
  std::string world_frame;
  std::string frame_prefix;
};

// Reads ~parameters; throws std::invalid_argument naming a bad value.
Settings read_settings(const ros::NodeHandle& pnh) {
  Settings s;
  s.task = hairl::param<std::string>(pnh, "task", "hopper");
  s.model_path = hairl::param<std::string>(pnh, "model", "");
  s.contact_forces = hairl::param(pnh, "contact_forces", false);
  s.seed = hairl::param(pnh, "seed", 0);
  const std::string mode = hairl::param<std::string>(pnh, "mode", "lockstep");
  if (mode == "lockstep") {
    s.mode = Mode::kLockstep;
  } else if (mode == "realtime") {
    s.mode = Mode::kRealtime;
  } else {
    throw std::invalid_argument("~mode is '" + mode +
                                "'; expected 'lockstep' or 'realtime'");
  }
  s.real_time_factor = hairl::param(pnh, "real_time_factor", 1.0);
  if (!(s.real_time_factor >= 0.0) || std::isinf(s.real_time_factor)) {
    throw std::invalid_argument(
        "~real_time_factor is " + std::to_string(s.real_time_factor) +
        "; expected a finite value >= 0 (0 runs as fast as possible)");
  }
  s.publish_rate = hairl::param(pnh, "publish_rate", 0.0);
  if (!(s.publish_rate >= 0.0)) {
    throw std::invalid_argument("~publish_rate is " +
                                std::to_string(s.publish_rate) +
                                "; expected >= 0 (0 publishes every step)");
  }
  if (s.seed < 0) {
    throw std::invalid_argument("~seed is " + std::to_string(s.seed) +
                                "; expected a non-negative integer");
  }
  s.auto_reset = hairl::param(pnh, "auto_reset", true);
  s.resend_timeout = hairl::param(pnh, "resend_timeout", 0.5);
  if (!(s.resend_timeout >= 0.0)) {
    throw std::invalid_argument("~resend_timeout is " +
                                std::to_string(s.resend_timeout) +
                                "; expected >= 0 seconds (0 never resends)");
  }
  s.publish_tf = hairl::param(pnh, "publish_tf", true);
  s.world_frame = hairl::param<std::string>(pnh, "world_frame", "world");
  s.frame_prefix = hairl::param<std::string>(pnh, "frame_prefix", "");
  return s;
}

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const Settings& settings)
      : settings_(settings) {
    std::shared_ptr<const hairl::Task> task = hairl::make_task(
        settings_.task, hairl::TaskOptions{settings_.contact_forces});
    if (settings_.model_path.empty()) {
      settings_.model_path =
          ros::package::getPath("hairl") + "/models/" + task->model_file();
    }
    hairl::ModelPtr model = hairl::load_model(settings_.model_path);
    env_ = std::make_unique<hairl::Env>(model, task, settings_.seed);
    poses_ = std::make_unique<hairl::PoseReader>(model);
    joints_ = hairl::joint_variables(*model);
    step_ns_ = static_cast<uint64_t>(std::llround(env_->dt() * 1e9));
    publish_clock_ = hairl::param(nh, "/use_sim_time", false);

    observation_pub_ = nh.advertise<hairl::Observation>("observation", 10,
                                                        /*latch=*/true);
    joint_state_pub_ =
        nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    marker_pub_ =
        nh.advertise<visualization_msgs::MarkerArray>("scene_markers", 2);
    if (publish_clock_) {
      clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    }
    action_sub_ = nh.subscribe("action", 10, &SimNode::on_action, this,
                               ros::TransportHints().tcpNoDelay());
    reset_srv_ = pnh.advertiseService("reset", &SimNode::on_reset, this);
    step_srv_ = pnh.advertiseService("step", &SimNode::on_step, this);
    pause_srv_ = pnh.advertiseService("pause", &SimNode::on_pause, this);
    info_srv_ = pnh.advertiseService("get_info", &SimNode::on_get_info, this);

    held_action_.setZero(env_->action_size());
    {
      std::lock_guard<std::mutex> lock(mutex_);
      env_->reset();
      publish_state(/*force=*/true);
    }
    ROS_INFO("sim_node: %s (%s), %d observations, %d actions, dt %.4f s, %s%s",
             task->name().c_str(), settings_.model_path.c_str(),
             env_->observation_size(), env_->action_size(), env_->dt(),
             settings_.mode == Mode::kLockstep ? "lockstep" : "realtime",
             publish_clock_ ? ", publishing /clock" : "");
    if (settings_.mode == Mode::kRealtime) {
      loop_ = std::thread(&SimNode::run_realtime, this);
    } else if (settings_.resend_timeout > 0.0) {
      resend_timer_ =
          nh.createWallTimer(ros::WallDuration(settings_.resend_timeout / 2),
                             &SimNode::resend_if_unanswered, this);
    }
  }

  ~SimNode() {
    running_ = false;
    if (loop_.joinable()) loop_.join();
  }

 private:
  // Steps the environment under mutex_; on success publishes and, when the
  // episode ended and auto_reset is on, starts the next one. Returns the
  // observation message of the step (the terminal one if it ended).
  bool step_locked(const Eigen::VectorXd& action, hairl::Observation* result,
                   std::string* error) {
    // A refused step answers with the current observation, so that a
    // client can go on from the reply.
    *result = last_observation_;
    if (paused_) {
      *error = "simulation is paused; call ~pause with data: false";
      return false;
    }
    if (env_->episode_done() && !settings_.auto_reset) {
      *error = "episode " + std::to_string(env_->episode()) +
               " has ended; call ~reset";
      return false;
    }
    try {
      env_->step(action);
    } catch (const std::exception& e) {
      *error = e.what();
      return false;
    }
    ++ticks_;
    *result = publish_state(/*force=*/env_->episode_done());
    if (env_->episode_done() && settings_.auto_reset) start_episode();
    return true;
  }

  void start_episode() {
    env_->reset();
    held_action_.setZero();  // realtime: every episode starts at rest
    ++ticks_;  // a reset takes one tick so that stamps never repeat
    publish_state(/*force=*/true);
  }

  hairl::Observation observation_message(const ros::Time& stamp) const {
    hairl::Observation msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = settings_.world_frame;
    msg.episode = env_->episode();
    msg.step = env_->step_index();
    msg.episode_time = env_->step_index() * env_->dt();
    const Eigen::VectorXd& obs = env_->observation();
    msg.observation.assign(obs.data(), obs.data() + obs.size());
    const hairl::EnvStep& last = env_->last_step();
    msg.reward = env_->step_index() == 0 ? 0.0 : last.reward;
    msg.terminated = last.terminated;
    msg.truncated = last.truncated;
    return msg;
  }

  // Publishes the current state; joint_states and tf at publish_rate (in
  // simulated time) unless `force`.
  hairl::Observation publish_state(bool force) {
    ros::Time stamp;
    stamp.fromNSec(ticks_ * step_ns_);
    if (publish_clock_) {
      rosgraph_msgs::Clock clock;
      clock.clock = stamp;
      clock_pub_.publish(clock);
    }
    hairl::Observation msg = observation_message(stamp);
    observation_pub_.publish(msg);
    stale_actions_.observed(stamp.toNSec());
    last_observation_ = msg;
    last_publish_ = ros::WallTime::now();

    const bool due = settings_.publish_rate <= 0.0 ||
                     (stamp - last_pose_stamp_).toSec() >=
                         1.0 / settings_.publish_rate - 1e-9;
    if (force || due || last_pose_stamp_.isZero()) {
      last_pose_stamp_ = stamp;
      publish_joints_and_poses(stamp);
    }
    return msg;
  }

  void publish_joints_and_poses(const ros::Time& stamp) {
    const mjData& data = env_->data();
    if (joint_state_pub_.getNumSubscribers() > 0) {
      sensor_msgs::JointState joints;
      joints.header.stamp = stamp;
      for (const auto& joint : joints_) {
        joints.name.push_back(joint.name);
        joints.position.push_back(data.qpos[joint.qpos_address]);
        const bool dof = joint.dof_address >= 0;
        joints.velocity.push_back(dof ? data.qvel[joint.dof_address] : 0.0);
        joints.effort.push_back(dof ? data.qfrc_actuator[joint.dof_address]
                                    : 0.0);
      }
      joint_state_pub_.publish(joints);
    }
    const mjModel& model = env_->model();
    if (!settings_.publish_tf && marker_pub_.getNumSubscribers() == 0) return;
    const mjData& poses = poses_->read(data);
    if (marker_pub_.getNumSubscribers() > 0) {
      // The option's text floats above the robot.
      const int root = hairl::robot_body(model);
      hairl::SceneMarkerSettings markers{
          settings_.world_frame,
          option_,
          {poses.xpos[3 * root], poses.xpos[3 * root + 1],
           poses.xpos[3 * root + 2] + 0.6}};
      marker_pub_.publish(hairl::scene_markers(hairl::scene_parts(model, poses),
                                               markers, stamp));
    }
    if (!settings_.publish_tf) return;
    // Every body, and `robot`: the robot's position without its turn, for a
    // viewer's camera to follow.
    std::vector<geometry_msgs::TransformStamped> transforms(model.nbody);
    for (int b = 1; b < model.nbody; ++b) {
      geometry_msgs::TransformStamped& t = transforms[b - 1];
      t.header.stamp = stamp;
      t.header.frame_id = settings_.world_frame;
      t.child_frame_id = settings_.frame_prefix + hairl::body_name(model, b);
      t.transform.translation.x = poses.xpos[3 * b];
      t.transform.translation.y = poses.xpos[3 * b + 1];
      t.transform.translation.z = poses.xpos[3 * b + 2];
      // MuJoCo stores quaternions as (w, x, y, z).
      t.transform.rotation.w = poses.xquat[4 * b];
      t.transform.rotation.x = poses.xquat[4 * b + 1];
      t.transform.rotation.y = poses.xquat[4 * b + 2];
      t.transform.rotation.z = poses.xquat[4 * b + 3];
    }
    geometry_msgs::TransformStamped& robot = transforms.back();
    const int root = hairl::robot_body(model);
    robot.header.stamp = stamp;
    robot.header.frame_id = settings_.world_frame;
    robot.child_frame_id = settings_.frame_prefix + "robot";
    robot.transform.translation.x = poses.xpos[3 * root];
    robot.transform.translation.y = poses.xpos[3 * root + 1];
    robot.transform.translation.z = poses.xpos[3 * root + 2];
    robot.transform.rotation.w = 1.0;
    tf_broadcaster_.sendTransform(transforms);
  }

  // Lockstep: an observation published while a controller's connection was
  // still being made can be lost, and the loop would wait forever. Repeat it
  // (same stamp: the stale-action guard keeps one step per observation)
  // when no step followed within resend_timeout.
  void resend_if_unanswered(const ros::WallTimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (paused_ || env_->episode_done() ||
        observation_pub_.getNumSubscribers() == 0 ||
        (ros::WallTime::now() - last_publish_).toSec() <
            settings_.resend_timeout) {
      return;
    }
    observation_pub_.publish(last_observation_);
    last_publish_ = ros::WallTime::now();
  }

  void on_action(const hairl::Action::ConstPtr& msg) {
    const Eigen::VectorXd action = Eigen::Map<const Eigen::VectorXd>(
        msg->action.data(), static_cast<Eigen::Index>(msg->action.size()));
    std::lock_guard<std::mutex> lock(mutex_);
    option_ = msg->option;
    std::string error;
    if (settings_.mode == Mode::kRealtime) {
      try {
        env_->check_action(action);
        held_action_ = action;
        return;
      } catch (const std::exception& e) {
        error = e.what();
      }
    } else if (!stale_actions_.accepts(msg->header.stamp.toNSec())) {
      ROS_DEBUG(
          "sim_node: dropped a stale action stamped %.3f; current "
          "observation is stamped %.3f",
          msg->header.stamp.toSec(), stale_actions_.current() * 1e-9);
      return;
    } else {
      hairl::Observation ignored;
      if (step_locked(action, &ignored, &error)) return;
    }
    if (action_warning_.ready()) {
      ROS_WARN("sim_node: action refused: %s", error.c_str());
    }
  }

  bool on_step(hairl::Step::Request& req, hairl::Step::Response& res) {
    if (settings_.mode == Mode::kRealtime) {
      res.success = false;
      res.message =
          "~step is for lockstep mode; in realtime mode publish on 'action'";
      std::lock_guard<std::mutex> lock(mutex_);
      res.observation = last_observation_;
      return true;
    }
    const Eigen::VectorXd action = Eigen::Map<const Eigen::VectorXd>(
        req.action.action.data(),
        static_cast<Eigen::Index>(req.action.action.size()));
    std::lock_guard<std::mutex> lock(mutex_);
    std::string error;
    res.success = step_locked(action, &res.observation, &error);
    res.message = res.success ? "" : error;
    if (!res.success && step_warning_.ready()) {
      ROS_WARN("sim_node: step refused: %s", error.c_str());
    }
    return true;
  }

  bool on_reset(hairl::Reset::Request& req, hairl::Reset::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (req.use_seed) {
      env_->reset(req.seed);
    } else {
      env_->reset();
    }
    ++ticks_;
    held_action_.setZero();
    res.observation = publish_state(/*force=*/true);
    res.success = true;
    res.message = "episode " + std::to_string(env_->episode()) + " started";
    return true;
  }

  bool on_pause(std_srvs::SetBool::Request& req,
                std_srvs::SetBool::Response& res) {
    paused_ = req.data;
    res.success = true;
    res.message = paused_ ? "paused" : "running";
    return true;
  }

  bool on_get_info(hairl::GetInfo::Request&, hairl::GetInfo::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    const mjModel& model = env_->model();
    res.task = env_->task().name();
    res.model_path = settings_.model_path;
    res.observation_dim = env_->observation_size();
    res.action_dim = env_->action_size();
    for (const auto& joint : joints_) res.joint_names.push_back(joint.name);
    res.actuator_names = hairl::actuator_names(model);
    const hairl::ControlRange range = hairl::control_range(model);
    res.action_low.assign(range.low.data(), range.low.data() + model.nu);
    res.action_high.assign(range.high.data(), range.high.data() + model.nu);
    res.dt = env_->dt();
    res.horizon = env_->task().horizon();
    res.frame_skip = env_->task().frame_skip();
    res.mode = settings_.mode == Mode::kLockstep ? "lockstep" : "realtime";
    res.real_time_factor = settings_.real_time_factor;
    return true;
  }

  // Realtime mode: one env step per dt / real_time_factor of wall time.
  void run_realtime() {
    using Clock = hairl::Pacer::Clock;
    hairl::Pacer pacer(env_->dt(), settings_.real_time_factor, Clock::now());
    while (running_ && ros::ok()) {
      if (paused_) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        pacer.restart(Clock::now());
        continue;
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        hairl::Observation ignored;
        std::string error;
        if (!step_locked(held_action_, &ignored, &error) &&
            realtime_warning_.ready()) {
          ROS_WARN("sim_node: %s", error.c_str());
        }
      }
      if (!pacer.unpaced())
        std::this_thread::sleep_until(pacer.next(Clock::now()));
    }
  }

  Settings settings_;
  std::unique_ptr<hairl::Env> env_;
  std::unique_ptr<hairl::PoseReader> poses_;
  std::vector<hairl::JointVariable> joints_;
  std::mutex mutex_;  // guards env_, poses_, ticks_, held_action_
  Eigen::VectorXd held_action_;
  int option_ = -1;  // of the last action received (the markers' colour)
  uint64_t step_ns_ = 0;
  // Simulated time in steps, never reset. It starts at one step: ROS reads
  // a zero stamp as unset, and a policy's answer to a zero-stamped first
  // observation would look unstamped to the stale-action guard and the bag
  // loader.
  uint64_t ticks_ = 1;
  ros::Time last_pose_stamp_;
  hairl::StaleActionGuard stale_actions_;  // lockstep: one step per observation
  hairl::Observation last_observation_;
  ros::WallTime last_publish_;
  WallThrottle action_warning_, step_warning_, realtime_warning_;
  ros::WallTimer resend_timer_;
  bool publish_clock_ = false;
  std::atomic<bool> paused_{false};
  std::atomic<bool> running_{true};
  std::thread loop_;

  ros::Publisher observation_pub_;
  ros::Publisher joint_state_pub_;
  ros::Publisher marker_pub_;
  ros::Publisher clock_pub_;
  ros::Subscriber action_sub_;
  ros::ServiceServer reset_srv_;
  ros::ServiceServer step_srv_;
  ros::ServiceServer pause_srv_;
  ros::ServiceServer info_srv_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::unique_ptr<SimNode> node;
  try {
    node = std::make_unique<SimNode>(nh, pnh, read_settings(pnh));
  } catch (const std::exception& e) {
    ROS_FATAL("sim_node cannot start: %s", e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
