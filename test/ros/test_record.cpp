// rostest probe of recording: 3 episodes of the shipped expert land in a
// closed bag that reads back with the actions the policy published.
#include <gtest/gtest.h>
#include <hairl/Action.h>
#include <sys/stat.h>

#include <mutex>
#include <set>

#include "hairl/ros/demo_bag.h"
#include "ros_test_helpers.h"

namespace {

using hairl::test::wait_for;

bool exists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

TEST(Record, ThreeEpisodesReadBackWithThePublishedActions) {
  ros::NodeHandle nh, pnh("~");
  const std::string bag = pnh.param<std::string>("bag", "");
  ASSERT_FALSE(bag.empty());
  std::mutex mutex;
  std::set<std::vector<double>> published;
  ros::Subscriber sub = nh.subscribe<hairl::Action>(
      "action", 1000, [&](const hairl::Action::ConstPtr& a) {
        std::lock_guard<std::mutex> lock(mutex);
        published.insert(a->action);
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  // The recorder renames BAG.active to BAG when it has closed it.
  ASSERT_TRUE(wait_for([&] { return exists(bag); }, 90.0)) << bag;
  EXPECT_FALSE(exists(bag + ".active"));
  ros::WallDuration(0.5).sleep();

  hairl::DemoLoadReport report;
  const hairl::Demonstrations demos =
      hairl::load_demo_bags({bag}, "hopper", &report);
  ASSERT_EQ(demos.episodes.size(), 3u);
  EXPECT_EQ(demos.observation_size, 11);
  EXPECT_EQ(demos.action_size, 3);
  EXPECT_FALSE(demos.annotated());  // a flat expert reports no options
  std::lock_guard<std::mutex> lock(mutex);
  size_t matched = 0, total = 0;
  for (const auto& e : demos.episodes) {
    EXPECT_GT(e.length(), 100);
    EXPECT_GT(e.total_reward(), 300.0);
    for (int t = 0; t < e.length(); ++t) {
      const Eigen::RowVectorXd row = e.actions.row(t);
      matched += published.count(
          std::vector<double>(row.data(), row.data() + row.size()));
      ++total;
    }
  }
  // The probe may have missed the first actions before it connected.
  EXPECT_GT(matched, total * 9 / 10);
  std::remove(bag.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return hairl::test::run_all_tests(argc, argv, "test_record");
}
