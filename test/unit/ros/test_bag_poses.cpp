// The robot's poses read back from a demonstration bag (for replays and
// videos). No ROS master needed.

#include <gtest/gtest.h>

#include "demo_bag_fixture.h"
#include "hairl/ros/bag_poses.h"
#include "hairl/ros/demo_bag.h"

namespace hairl {
namespace {

using test::DemoBagTest;
using test::Entry;
using test::join;

// Joint states stamped like an episode's observations, encoding (episode,
// step) in their positions.
std::vector<Entry> joint_states(uint64_t id, int length, double start) {
  std::vector<Entry> out;
  for (int t = 0; t <= length; ++t) {
    sensor_msgs::JointState j;
    j.header.stamp = ros::Time(start + t * 0.01);
    j.name = {"rootx", "root/rot_w"};
    j.position = {id * 1000.0 + t, 1.0};
    out.push_back(
        {start + t * 0.01 + 0.0005,
         [j](DemoBagWriter& w, const ros::Time& at) { w.write(at, j); }});
  }
  return out;
}

TEST_F(DemoBagTest, PosesComeWithTheirEpisodeOptionAndReturn) {
  sensor_msgs::JointState stray;  // stamped like no observation: not a step
  stray.header.stamp = ros::Time(9.0);
  stray.name = {"rootx"};
  stray.position = {-1.0};
  write_bag("poses.bag",
            join({episode(1, 5, 1.0, 2),
                  joint_states(1, 5, 1.0),
                  episode(2, 3, 2.0, 0),
                  joint_states(2, 3, 2.0),
                  {{9.0, [stray](DemoBagWriter& w, const ros::Time& at) {
                      w.write(at, stray);
                    }}}}));
  const BagPoses poses = read_bag_poses(path("poses.bag"));
  EXPECT_EQ(poses.task, "hopper");
  EXPECT_NEAR(poses.period, 0.01, 1e-6);
  ASSERT_EQ(poses.episodes.size(), 2u);
  const BagEpisode& first = poses.episodes[0];
  EXPECT_EQ(first.episode, 1u);
  ASSERT_EQ(first.poses.size(), 6u);  // steps 0-5, the terminal state too
  for (int t = 0; t <= 5; ++t) {
    const BagPose& p = first.poses[t];
    EXPECT_EQ(p.names, (std::vector<std::string>{"rootx", "root/rot_w"}));
    EXPECT_EQ(p.positions[0], 1000.0 + t);
    EXPECT_EQ(p.option, t < 5 ? 2 : -1) << t;  // no action answers the end
    EXPECT_EQ(p.episode_return, t) << t;
  }
  EXPECT_EQ(poses.episodes[1].poses.size(), 4u);
  EXPECT_EQ(poses.episodes[1].poses[1].option, 0);
  EXPECT_EQ(read_bag_poses(path("poses.bag"), 1).episodes.size(), 1u);
}

TEST_F(DemoBagTest, ABagWithoutPosesIsRefusedByName) {
  write_bag("no_poses.bag", episode(1, 5, 1.0));
  try {
    read_bag_poses(path("no_poses.bag"));
    FAIL() << "a bag without joint states gave poses";
  } catch (const DemoBagError& e) {
    EXPECT_NE(std::string(e.what()).find("no 'joint_states'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hairl
