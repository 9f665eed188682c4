// make run's demo: drives a running sim_node through its services with three
// scripted controllers and says what happened.
#include <hairl/GetInfo.h>
#include <hairl/Reset.h>
#include <hairl/Step.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "hairl/core/stopwatch.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_demo");
  ros::NodeHandle nh, pnh("~");
  const std::string sim = pnh.param<std::string>("sim", "/sim_node");
  if (!ros::service::waitForService(sim + "/get_info", ros::Duration(30))) {
    ROS_ERROR("sim_demo: no %s/get_info after 30 s", sim.c_str());
    return 1;
  }
  hairl::GetInfo info;
  ros::service::call(sim + "/get_info", info);
  const auto& i = info.response;
  std::printf("\nhairl simulator demo: task %s, model %s\n", i.task.c_str(),
              i.model_path.c_str());
  std::printf("  observation %u, action %u (", i.observation_dim, i.action_dim);
  for (size_t k = 0; k < i.actuator_names.size(); ++k) {
    std::printf("%s%s", k ? ", " : "", i.actuator_names[k].c_str());
  }
  std::printf("), dt %.3f s, horizon %u steps, %s mode\n", i.dt, i.horizon,
              i.mode.c_str());

  ros::ServiceClient step = nh.serviceClient<hairl::Step>(sim + "/step", true);
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = static_cast<int>(i.action_dim);
  struct Controller {
    const char* name;
    std::function<double(int joint, int t)> act;
  };
  const Controller controllers[] = {
      {"zero torque", [](int, int) { return 0.0; }},
      {"sine gait (1.5 Hz)",
       [&](int j, int t) {
         return 0.8 * std::sin(2 * M_PI * 1.5 * t * i.dt + j * M_PI / n);
       }},
      {"uniform random", [&](int, int) { return unit(gen); }},
  };

  int seed = 0;
  for (const auto& controller : controllers) {
    hairl::Reset reset;
    reset.request.use_seed = true;
    reset.request.seed = seed++;
    ros::service::call(sim + "/reset", reset);
    double ret = 0.0;
    int t = 0;
    std::string end = "still running";
    const auto start = hairl::Clock::now();
    for (; t < static_cast<int>(i.horizon); ++t) {
      hairl::Step srv;
      srv.request.action.option = -1;
      for (int j = 0; j < n; ++j)
        srv.request.action.action.push_back(controller.act(j, t));
      if (!step.call(srv) || !srv.response.success) {
        end = "step refused: " + srv.response.message;
        break;
      }
      ret += srv.response.observation.reward;
      if (srv.response.observation.terminated) {
        end = "fell (terminated)";
        ++t;
        break;
      }
      if (srv.response.observation.truncated) {
        end = "time limit (truncated)";
        ++t;
        break;
      }
    }
    const double secs = hairl::seconds_since(start);
    std::printf("  %-20s %4d steps, return %8.2f, %s, %.0f steps/s via ~step\n",
                controller.name, t, ret, end.c_str(), t / secs);
  }
  // Bad input: the node refuses it and keeps stepping.
  hairl::Step bad;
  bad.request.action.action.assign(n + 1, 0.0);
  step.call(bad);
  std::printf("  wrong-length action refused: %s\n",
              bad.response.message.c_str());
  std::printf("sim_demo done: the simulator ran %d scripted episodes.\n\n",
              seed);
  return 0;
}
