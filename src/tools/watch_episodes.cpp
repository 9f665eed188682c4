// watch_episodes: prints each finished episode seen on `observation` (length,
// return, how it ended, options used) and exits after _episodes:=N.
//
//   rosrun hairl watch_episodes [_episodes:=3] [_timeout:=120]
#include <hairl/Action.h>
#include <hairl/Observation.h>
#include <ros/ros.h>

#include <cstdio>
#include <set>

int main(int argc, char** argv) {
  ros::init(argc, argv, "watch_episodes", ros::init_options::AnonymousName);
  ros::NodeHandle nh, pnh("~");
  const int episodes = pnh.param("episodes", 3);
  const double timeout = pnh.param("timeout", 120.0);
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
