<?xml version="1.0"?>
<package format="3">
  <name>hairl</name>
  <version>0.1.0</version>
  <description>
    Option-aware Adversarial Inverse Reinforcement Learning (H-AIRL) for ROS:
    learns a hierarchical policy and the expert's reward from unsegmented
    demonstrations, with MuJoCo task environments and a simulator node.
  </description>
  <maintainer email="hairl@example.org">hairl developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>rosbag</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>mujoco</depend>
  <depend>zlib</depend>
  <exec_depend>gnuplot</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
