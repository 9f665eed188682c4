// trainer_node: the learning side of hairl on ROS. Today it records
// demonstrations from a running system (~record_demos); training and
// evaluation services come with the H-AIRL trainer. Recording lives in
// hairl::DemoRecording; this file only translates.
#include <hairl/GetInfo.h>
#include <hairl/RecordDemos.h>
#include <hairl/RecordProgress.h>
#include <ros/ros.h>

#include <memory>

#include "hairl/ros/demo_recording.h"

namespace {

class TrainerNode {
 public:
  TrainerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh) {
    pnh.param<std::string>("sim", sim_, "/sim_node");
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
    const auto hints = ros::TransportHints().tcpNoDelay();
    subs_.push_back(nh_.subscribe("observation", 1000,
                                  &TrainerNode::on_observation, this, hints));
    subs_.push_back(nh_.subscribe<hairl::Action>(
        "action", 1000,
        [this](const hairl::Action::ConstPtr& m) {
          if (recording_) recording_->add(*m);
        },
        ros::VoidConstPtr(), hints));
    res.success = true;
    res.message = "recording " + std::to_string(req.episodes) + " " +
                  demo.task + " episodes to " + req.bag +
                  "; progress on ~record_progress";
    ROS_INFO("trainer_node: %s", res.message.c_str());
    return true;
  }

  void on_observation(const hairl::Observation::ConstPtr& msg) {
    if (!recording_) return;
    const int before = recording_->episodes();
    recording_->add(*msg);
    if (recording_->episodes() > before) publish_progress(false, "");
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
  TrainerNode node(nh, pnh);
  ros::spin();
  return 0;
}
