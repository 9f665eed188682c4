// policy_node: a checkpointed (hierarchical) policy on ROS.
//
// Answers every observation that is neither terminated nor truncated with an
// Action carrying the observation's header, the chosen option and the
// high level's option probabilities. All inference lives in
// hairl::PolicyRunner; this file only translates.
#include <hairl/Action.h>
#include <hairl/LoadCheckpoint.h>
#include <hairl/Observation.h>
#include <hairl/OptionSwitch.h>
#include <hairl/SetOption.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>

#include <memory>

#include "hairl/nn/threads.h"
#include "hairl/rl/policy_runner.h"
#include "hairl/ros/params.h"
#include "hairl/sim/task.h"

namespace {

class PolicyNode {
 public:
  PolicyNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    std::string path;
    if (!pnh.getParam("checkpoint", path) || path.empty()) {
      throw std::invalid_argument(
          "~checkpoint is not set; expected the path of a policy checkpoint");
    }
    const int seed = hairl::param(pnh, "seed", 0);
    if (seed < 0) {
      throw std::invalid_argument("~seed is " + std::to_string(seed) +
                                  "; expected a non-negative integer");
    }
    seed_ = static_cast<uint64_t>(seed);
    expected_task_ = hairl::param<std::string>(pnh, "task", "");
    runner_ = load(path);
    const bool deterministic = hairl::param(pnh, "deterministic", true);
    runner_->set_deterministic(deterministic);
    const int locked = hairl::param(pnh, "locked_option", -1);
    runner_->lock_option(locked);  // throws for an option out of range

    action_pub_ = nh.advertise<hairl::Action>("action", 10);
    option_pub_ = pnh.advertise<hairl::OptionSwitch>("option", 10, true);
    observation_sub_ =
        nh.subscribe("observation", 10, &PolicyNode::on_observation, this,
                     ros::TransportHints().tcpNoDelay());
    set_option_srv_ =
        pnh.advertiseService("set_option", &PolicyNode::on_set_option, this);
    load_srv_ = pnh.advertiseService("load_checkpoint",
                                     &PolicyNode::on_load_checkpoint, this);
    deterministic_srv_ = pnh.advertiseService(
        "set_deterministic", &PolicyNode::on_set_deterministic, this);
    ROS_INFO("policy_node: %s", describe(*runner_).c_str());
  }

 private:
  std::unique_ptr<hairl::PolicyRunner> load(const std::string& path) const {
    auto runner = std::make_unique<hairl::PolicyRunner>(path, seed_);
    const std::string& task =
        expected_task_.empty() && runner_ ? runner_->task() : expected_task_;
    // A task's variants share its observations and actions (changed
    // dynamics: a hopper policy runs in hopper_heavy_torso).
    if (!task.empty() && !hairl::same_base_task(runner->task(), task)) {
      throw std::invalid_argument("checkpoint '" + path + "' is for " +
                                  runner->task() + "; this node runs " + task);
    }
    return runner;
  }

  static std::string describe(const hairl::PolicyRunner& r) {
    return r.checkpoint_path() + " (" + r.task() + ", " +
           std::to_string(r.num_options()) + " option(s), " +
           std::to_string(r.training_steps()) + " training steps, " +
           (r.deterministic() ? "deterministic" : "stochastic") + ")";
  }

  void on_observation(const hairl::Observation::ConstPtr& obs) {
    if (obs->terminated || obs->truncated) return;  // the next one starts
    // The simulator repeats an observation whose answer it never got (a
    // message lost while connections were being made): answer it again,
    // with the same decision.
    if (last_action_.header.stamp == obs->header.stamp &&
        last_episode_ == obs->episode && !last_action_.action.empty()) {
      action_pub_.publish(last_action_);
      return;
    }
    if (obs->step == 0) {
      runner_->start_episode();
      last_option_ = -1;
    }
    hairl::Decision decision;
    try {
      decision = runner_->act(Eigen::Map<const Eigen::VectorXd>(
          obs->observation.data(),
          static_cast<Eigen::Index>(obs->observation.size())));
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(1.0, "policy_node: observation refused: %s", e.what());
      return;
    }
    hairl::Action action;
    action.header = obs->header;
    action.action.assign(decision.action.data(),
                         decision.action.data() + decision.action.size());
    // A flat policy has no options to report: demonstrations recorded
    // from it are unannotated.
    const bool has_options = runner_->num_options() > 1;
    action.option = has_options ? decision.option : -1;
    if (has_options) {
      action.option_probabilities.assign(
          decision.option_probs.data(),
          decision.option_probs.data() + decision.option_probs.size());
    }
    action_pub_.publish(action);
    last_action_ = action;
    last_episode_ = obs->episode;

    // Every episode start is reported, a flat policy's one option (0)
    // included, so `rostopic echo ~option` shows something for any policy;
    // an option policy also reports every switch.
    const bool locked = runner_->locked_option() >= 0;
    if (obs->step == 0 || (has_options && (decision.option != last_option_ ||
                                           locked != last_locked_))) {
      hairl::OptionSwitch change;
      change.header = obs->header;
      change.episode = obs->episode;
      change.step = obs->step;
      change.previous = last_option_;
      change.option = decision.option;
      change.locked = locked;
      option_pub_.publish(change);
      last_option_ = decision.option;
      last_locked_ = locked;
    }
  }

  bool on_set_option(hairl::SetOption::Request& req,
                     hairl::SetOption::Response& res) {
    try {
      runner_->lock_option(req.option);
      res.success = true;
      res.message = req.option < 0 ? "option lock released"
                                   : "low level locked to option " +
                                         std::to_string(req.option);
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
    }
    ROS_INFO("policy_node: set_option %d: %s", req.option, res.message.c_str());
    return true;
  }

  bool on_load_checkpoint(hairl::LoadCheckpoint::Request& req,
                          hairl::LoadCheckpoint::Response& res) {
    try {
      std::unique_ptr<hairl::PolicyRunner> next = load(req.path);
      next->set_deterministic(runner_->deterministic());
      // A lock survives the swap when the new policy has that option.
      const int locked = runner_->locked_option();
      std::string lock;
      if (locked >= 0 && next->num_options() > 1 &&
          locked < next->num_options()) {
        next->lock_option(locked);
        lock = "; option " + std::to_string(locked) + " stays locked";
      } else if (locked >= 0) {
        lock = "; the lock on option " + std::to_string(locked) +
               " is released (the new policy has " +
               std::to_string(next->num_options()) + " option(s))";
      }
      runner_ = std::move(next);
      last_option_ = -1;
      last_action_ = hairl::Action();
      // Watchers of the latched ~option learn of the swap at once.
      hairl::OptionSwitch change;
      change.header.stamp = ros::Time::now();
      change.episode = last_episode_;
      change.previous = -1;
      change.option = runner_->locked_option();
      change.locked = runner_->locked_option() >= 0;
      option_pub_.publish(change);
      last_locked_ = change.locked;
      res.success = true;
      res.message = "now running " + describe(*runner_) + lock;
      ROS_INFO("policy_node: %s", res.message.c_str());
    } catch (const std::exception& e) {
      res.success = false;
      res.message =
          std::string(e.what()) + "; the previous policy keeps running";
      ROS_ERROR("policy_node: load_checkpoint refused: %s",
                res.message.c_str());
    }
    return true;
  }

  bool on_set_deterministic(std_srvs::SetBool::Request& req,
                            std_srvs::SetBool::Response& res) {
    runner_->set_deterministic(req.data);
    res.success = true;
    res.message = req.data ? "deterministic: argmax option, mean action"
                           : "stochastic: sampled option and action";
    return true;
  }

  uint64_t seed_ = 0;
  std::string expected_task_;
  std::unique_ptr<hairl::PolicyRunner> runner_;
  int last_option_ = -1;
  bool last_locked_ = false;
  hairl::Action last_action_;  // the answer to the latest observation
  uint64_t last_episode_ = 0;
  ros::Publisher action_pub_;
  ros::Publisher option_pub_;
  ros::Subscriber observation_sub_;
  ros::ServiceServer set_option_srv_;
  ros::ServiceServer load_srv_;
  ros::ServiceServer deterministic_srv_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "policy_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::unique_ptr<PolicyNode> node;
  try {
    const int threads = hairl::param(pnh, "threads", 1);
    if (threads < 1) {
      throw std::invalid_argument("~threads is " + std::to_string(threads) +
                                  "; expected at least 1");
    }
    hairl::set_compute_threads(threads);
    node = std::make_unique<PolicyNode>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("policy_node cannot start: %s", e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
