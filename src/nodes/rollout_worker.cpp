// rollout_worker: rolls out slices of a trainer's environment batch
// (~rollout_job, hairl/RolloutJob) on this machine. A job carries the
// slice's state and the policy, so the worker holds nothing between jobs;
// all the work lives in hairl::SliceWorker, this file only translates.
// One job at a time: start one worker per core.
#include <hairl/RolloutJob.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <std_msgs/UInt64.h>

#include <memory>

#include "hairl/core/stopwatch.h"
#include "hairl/nn/threads.h"
#include "hairl/rl/slice_job.h"
#include "hairl/ros/params.h"

namespace {

std::string bytes_of(const std::vector<uint8_t>& v) {
  return std::string(v.begin(), v.end());
}

std::vector<uint8_t> bytes_to_message(const std::string& s) {
  return std::vector<uint8_t>(s.begin(), s.end());
}

class RolloutWorkerNode {
 public:
  explicit RolloutWorkerNode(ros::NodeHandle& pnh)
      : worker_(hairl::param<std::string>(
            pnh, "models", ros::package::getPath("hairl") + "/models")) {
    // Latched: `rostopic echo -n1 ~jobs` tells whether a trainer uses it.
    jobs_pub_ = pnh.advertise<std_msgs::UInt64>("jobs", 1, /*latch=*/true);
    publish_jobs();
    server_ =
        pnh.advertiseService("rollout_job", &RolloutWorkerNode::on_job, this);
    ROS_INFO("rollout_worker: ready on %s", server_.getService().c_str());
  }

 private:
  bool on_job(hairl::RolloutJob::Request& req,
              hairl::RolloutJob::Response& res) {
    hairl::SliceJob job;
    job.version = req.version;
    job.task = req.task;
    job.first_env = static_cast<int>(req.first_env);
    job.envs = static_cast<int>(req.envs);
    job.steps = static_cast<int>(req.steps);
    job.clip_actions = req.clip_actions;
    job.argmax_envs = static_cast<int>(req.argmax_envs);
    job.slice_state = bytes_of(req.slice_state);
    job.policy = bytes_of(req.policy);
    const auto start = hairl::Clock::now();
    try {
      const hairl::SliceJobResult result = worker_.run(job);
      res.rollout = bytes_to_message(result.rollout);
      res.slice_state = bytes_to_message(result.slice_state);
      res.success = true;
      ++jobs_;
      publish_jobs();
      ROS_DEBUG("rollout_worker: %s environments %d-%d, %d steps in %.3f s",
                job.task.c_str(), job.first_env, job.first_env + job.envs - 1,
                job.steps, hairl::seconds_since(start));
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
      ROS_WARN("rollout_worker: job refused: %s", e.what());
    }
    return true;
  }

  void publish_jobs() {
    std_msgs::UInt64 count;
    count.data = jobs_;
    jobs_pub_.publish(count);
  }

  hairl::SliceWorker worker_;
  ros::ServiceServer server_;
  ros::Publisher jobs_pub_;
  uint64_t jobs_ = 0;  // rolled out
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "rollout_worker");
  ros::NodeHandle pnh("~");
  std::unique_ptr<RolloutWorkerNode> node;
  try {
    hairl::set_compute_threads(1);
    node = std::make_unique<RolloutWorkerNode>(pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("rollout_worker cannot start: %s", e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
