// ROS lockstep benchmark against a running sim_node: env steps per second
// through the ~step service (persistent connection) and through the
// action -> observation topic round trip.
//
//   rosrun hairl hairl_bench_ros [_steps:=5000] [_raw_env_rate:=R]
//   [_sim:=/sim_node]
#include <hairl/Action.h>
#include <hairl/GetInfo.h>
#include <hairl/Observation.h>
#include <hairl/Reset.h>
#include <hairl/Step.h>
#include <ros/ros.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <random>
#include <thread>

#include "hairl/core/stopwatch.h"

namespace {
using hairl::Clock;
using hairl::seconds_since;

bool wait_until(const std::function<bool()>& done, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

void print_row(const char* what, double rate, double raw_env_rate) {
  if (raw_env_rate > 0) {
    std::printf("%-34s %14.0f %17.3f x raw env step\n", what, rate,
                raw_env_rate / rate);
  } else {
    std::printf("%-34s %14.0f\n", what, rate);
  }
}
// Counts observations of the running sim <-> policy loop.
int bench_deploy(ros::NodeHandle& nh, int steps) {
  std::atomic<int> received{0};
  ros::Subscriber sub = nh.subscribe<hairl::Observation>(
      "observation", 1000,
      [&](const hairl::Observation::ConstPtr&) { ++received; },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::AsyncSpinner spinner(1);
  spinner.start();
  if (!wait_until([&] { return received > 100; }, 30.0)) {
    std::fprintf(stderr, "no deploy loop running (observations: %d)\n",
                 received.load());
    return 1;
  }
  const int start_count = received;
  const auto start = Clock::now();
  wait_until([&] { return received - start_count >= steps; }, 60.0);
  const double rate = (received - start_count) / seconds_since(start);
  std::printf("deploy loop sim_node <-> policy_node (lockstep)\n");
  print_row("closed-loop env steps", rate, 0.0);
  std::printf("target >= 1000 env steps/s: %s\n",
              rate >= 1000 ? "met" : "NOT met");
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "hairl_bench_ros", ros::init_options::AnonymousName);
  ros::NodeHandle nh, pnh("~");
  const int steps = pnh.param("steps", 5000);
  const double raw_env_rate = pnh.param("raw_env_rate", 0.0);
  const std::string sim = pnh.param<std::string>("sim", "/sim_node");
  const std::string mode = pnh.param<std::string>("mode", "lockstep");
  if (mode == "deploy") return bench_deploy(nh, steps);
  if (mode != "lockstep") {
    std::fprintf(stderr, "_mode is '%s'; expected lockstep or deploy\n",
                 mode.c_str());
    return 2;
  }

  if (!ros::service::waitForService(sim + "/get_info", ros::Duration(30))) {
    std::fprintf(stderr, "no %s/get_info service after 30 s\n", sim.c_str());
    return 1;
  }
  hairl::GetInfo info;
  ros::service::call(sim + "/get_info", info);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto random_action = [&] {
    hairl::Action a;
    a.option = -1;
    a.action.resize(info.response.action_dim);
    for (auto& v : a.action) v = unit(gen);
    return a;
  };

  // 1. The ~step service over one persistent connection.
  ros::ServiceClient step = nh.serviceClient<hairl::Step>(sim + "/step", true);
  hairl::Reset reset;
  ros::service::call(sim + "/reset", reset);
  auto start = Clock::now();
  for (int k = 0; k < steps; ++k) {
    hairl::Step srv;
    srv.request.action = random_action();
    if (!step.call(srv) || !srv.response.success) {
      std::fprintf(stderr, "step %d failed: %s\n", k,
                   srv.response.message.c_str());
      return 1;
    }
  }
  const double service_rate = steps / seconds_since(start);

  // 2. Topics: answer every non-terminal observation with an action.
  std::mutex mutex;
  std::condition_variable cv;
  int received = 0;
  ros::Publisher action_pub = nh.advertise<hairl::Action>("action", 10);
  ros::Subscriber sub = nh.subscribe<hairl::Observation>(
      "observation", 10,
      [&](const hairl::Observation::ConstPtr& obs) {
        std::lock_guard<std::mutex> lock(mutex);
        ++received;
        cv.notify_all();
        if (obs->terminated || obs->truncated) return;  // the next one starts
        hairl::Action a = random_action();
        a.header = obs->header;
        action_pub.publish(a);
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const auto connect_deadline = Clock::now() + std::chrono::seconds(10);
  while (action_pub.getNumSubscribers() == 0 &&
         Clock::now() < connect_deadline) {
    ros::WallDuration(0.01).sleep();
  }
  {
    std::unique_lock<std::mutex> lock(mutex);
    received = 0;
  }
  start = Clock::now();
  ros::service::call(sim + "/reset", reset);  // its observation starts the loop
  {
    std::unique_lock<std::mutex> lock(mutex);
    if (!cv.wait_for(lock, std::chrono::seconds(60),
                     [&] { return received >= steps; })) {
      std::fprintf(stderr, "topic loop stalled after %d observations\n",
                   received);
      return 1;
    }
  }
  const double topic_rate = steps / seconds_since(start);
  spinner.stop();

  std::printf("ROS lockstep (%s, %d steps each)\n", info.response.task.c_str(),
              steps);
  print_row("~step service (persistent)", service_rate, raw_env_rate);
  print_row("action/observation topics", topic_rate, raw_env_rate);
  const bool ok = service_rate >= 2000 && topic_rate >= 2000;
  std::printf("target >= 2000 env steps/s: %s\n", ok ? "met" : "NOT met");
  return 0;
}
