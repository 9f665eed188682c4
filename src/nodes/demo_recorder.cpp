// demo_recorder: records demonstrations (observation, action, joint_states,
// /clock and one demo_info) into a bag, for ~episodes whole episodes or
// until stopped. The bag is written as PATH.active and renamed to PATH when
// closed, also on Ctrl-C, so every finished episode is kept; the reader
// drops the unfinished one. Recording lives in hairl::DemoRecording.
#include <hairl/GetInfo.h>
#include <ros/ros.h>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "hairl/ros/demo_recording.h"
#include "hairl/ros/launch_end.h"
#include "hairl/ros/params.h"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

// The simulator's description of what it runs, as a bag's demo_info.
hairl::DemoInfo sim_info(const std::string& sim, const std::string& source) {
  if (!ros::service::waitForService(sim + "/get_info", ros::Duration(30))) {
    throw std::runtime_error("no " + sim + "/get_info service after 30 s");
  }
  hairl::GetInfo info;
  if (!ros::service::call(sim + "/get_info", info)) {
    throw std::runtime_error(sim + "/get_info failed");
  }
  return hairl::demo_info(info.response, source);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "demo_recorder", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<hairl::DemoRecording> recording;
  std::vector<ros::Subscriber> subs;
  // Under roslaunch, the end of the recording (or a failure) ends the launch.
  bool exit_when_done = false;
  try {
    exit_when_done = hairl::param(pnh, "exit_when_done", false);
    std::string path;
    if (!pnh.getParam("bag", path) || path.empty()) {
      throw std::invalid_argument(
          "~bag is not set; expected the bag path to write");
    }
    const int episodes = hairl::param(pnh, "episodes", 0);
    const hairl::DemoInfo info =
        sim_info(hairl::param<std::string>(pnh, "sim", "/sim_node"),
                 hairl::param<std::string>(pnh, "source", ""));
    recording = std::make_unique<hairl::DemoRecording>(path, info, episodes);
    auto& r = *recording;
    subs = hairl::subscribe_recording(nh, r, [&r] {
      ROS_INFO("demo_recorder: episode %llu recorded (%llu steps), %d so far",
               static_cast<unsigned long long>(r.last_episode().id),
               static_cast<unsigned long long>(r.last_episode().steps),
               r.episodes());
    });
    ROS_INFO("demo_recorder: recording %s demonstrations to %s (%s)",
             info.task.c_str(), path.c_str(),
             episodes ? (std::to_string(episodes) + " episodes").c_str()
                      : "until stopped");
  } catch (const std::exception& e) {
    ROS_FATAL("demo_recorder cannot start: %s", e.what());
    if (exit_when_done) hairl::end_launch();
    return 1;
  }
  while (!g_stop && !recording->done() && ros::ok()) {
    ros::spinOnce();
    ros::WallDuration(0.001).sleep();
  }
  subs.clear();
  try {
    recording->close();
  } catch (const std::exception& e) {
    ROS_FATAL("demo_recorder: %s", e.what());
    if (exit_when_done) hairl::end_launch();
    return 1;
  }
  std::printf(
      "demo_recorder: %d whole episode(s), %llu steps in %s (%d skipped: "
      "actions missing)\n",
      recording->episodes(),
      static_cast<unsigned long long>(recording->steps()),
      recording->path().c_str(), recording->skipped());
  std::fflush(stdout);
  if (exit_when_done && !g_stop) hairl::end_launch();
  ros::shutdown();
  return 0;
}
