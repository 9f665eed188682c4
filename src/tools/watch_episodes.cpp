// watch_episodes: prints each finished episode seen on `observation` (length,
// return, how it ended, options used) and exits after _episodes:=N.
//
//   rosrun hairl watch_episodes [_episodes:=3] [_timeout:=120]
#include <hairl/Action.h>
#include <hairl/Observation.h>
#include <ros/ros.h>

#include <cstdio>
#include <set>
#include <string>

#include "arguments.h"
#include "hairl/ros/params.h"

namespace {
constexpr char kUsage[] =
    "usage: rosrun hairl watch_episodes [_episodes:=N] [_timeout:=SECONDS]\n"
    "  prints each whole episode seen on 'observation' (length, return, how\n"
    "  it ended, the options on 'action') and exits after N of them\n"
    "  (default 3), or with status 1 after SECONDS of wall time (120)\n";
}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) {
    return hairl::show_usage(kUsage);
  }
  ros::init(argc, argv, "watch_episodes", ros::init_options::AnonymousName);
  ros::NodeHandle nh, pnh("~");
  int episodes = 3;
  double timeout = 120.0;
  try {
    episodes = hairl::param(pnh, "episodes", 3);
    timeout = hairl::param(pnh, "timeout", 120.0);
    if (episodes < 1 || timeout <= 0) {
      throw std::invalid_argument("~episodes is " + std::to_string(episodes) +
                                  " and ~timeout " + std::to_string(timeout) +
                                  "; expected at least 1 and above 0");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "watch_episodes: %s\n%s", e.what(), kUsage);
    return 2;
  }
  int finished = 0;
  double total = 0.0;
  uint64_t episode = 0;
  bool whole = false;  // the current episode was seen from its first step
  std::set<int> options;
  const ros::WallTime start = ros::WallTime::now();
  ros::Subscriber actions = nh.subscribe<hairl::Action>(
      "action", 100,
      [&](const hairl::Action::ConstPtr& a) { options.insert(a->option); });
  ros::Subscriber sub = nh.subscribe<hairl::Observation>(
      "observation", 1000, [&](const hairl::Observation::ConstPtr& o) {
        if (o->episode != episode) {
          episode = o->episode;
          whole = o->step == 0;
          total = 0.0;
          options.clear();
        }
        total += o->reward;
        // Episodes already running when we subscribed are not reported.
        if (!whole || (!o->terminated && !o->truncated)) return;
        std::printf("  episode %3llu: %4u steps, return %8.1f, %s, option(s)",
                    static_cast<unsigned long long>(o->episode), o->step, total,
                    o->terminated ? "terminated" : "time limit");
        for (int k : options) std::printf(" %d", k);
        std::printf("\n");
        std::fflush(stdout);
        if (++finished >= episodes) ros::shutdown();
      });
  while (ros::ok()) {
    ros::spinOnce();
    if ((ros::WallTime::now() - start).toSec() > timeout) {
      std::fprintf(stderr, "watch_episodes: %d of %d episodes after %.0f s\n",
                   finished, episodes, timeout);
      return 1;
    }
    ros::WallDuration(0.001).sleep();
  }
  return 0;
}
