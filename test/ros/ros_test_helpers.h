// What the rostest probes share.
#pragma once

#include <ros/ros.h>

#include <functional>

namespace hairl::test {

// Waits in wall time (simulated time may stand still) until `done` holds.
inline bool wait_for(const std::function<bool()>& done, double seconds = 20.0) {
  const ros::WallTime deadline =
      ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < deadline) {
    if (done()) return true;
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

// gtest's main for a rostest node.
inline int run_all_tests(int argc, char** argv, const char* node_name) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node_name);
  ros::NodeHandle keep_alive;
  return RUN_ALL_TESTS();
}

}  // namespace hairl::test
