// Demonstration bags: writing, reading back whatever the message order, and
// a clear error or warning for every kind of bad bag. No ROS master needed.

#include <gtest/gtest.h>

#include <fstream>

#include "../../command.h"
#include "../test_helpers.h"
#include "demo_bag_fixture.h"
#include "hairl/ros/demo_bag.h"

namespace hairl {
namespace {

using test::DemoBagTest;
using test::Entry;
using test::join;
using test::kAct;
using test::kObs;

TEST_F(DemoBagTest, EpisodesAreRebuiltWhateverTheOrder) {
  // Two episodes interleaved in time, and steps written in reverse order.
  auto a = episode(1, 5, 1.0), b = episode(2, 7, 1.005);
  std::reverse(a.begin(), a.end());
  write_bag("interleaved.bag", join({a, b}));
  DemoLoadReport report;
  const Demonstrations d =
      load_demo_bags({path("interleaved.bag")}, "hopper", &report);
  ASSERT_EQ(d.episodes.size(), 2u);
  EXPECT_EQ(d.task, "hopper");
  EXPECT_EQ(d.steps(), 12u);
  const DemoEpisode& e1 = d.episodes[0];
  ASSERT_EQ(e1.length(), 5);
  for (int t = 0; t < 5; ++t) {
    EXPECT_EQ(e1.observations(t, 0), 1000.0 + t);
    EXPECT_EQ(e1.actions(t, 2), -(1000.0 + t));  // the action stamped for it
    EXPECT_EQ(e1.rewards[t], 1.0);
  }
  EXPECT_TRUE(e1.terminated);
  EXPECT_FALSE(d.annotated());
  EXPECT_TRUE(report.warnings.empty());
}

// A policy's answer to a zero-stamped first observation (bags recorded
// before the simulator's clock started one step in) is its stamped answer,
// and every action is the one stamped for its step even when it came in
// after the next observation.
TEST_F(DemoBagTest, ActionsAreMatchedByStampWhenTheyComeLate) {
  std::vector<Entry> entries = episode(1, 5, 0.0);  // stamps from 0
  for (Entry& e : entries) {
    const bool is_action = std::lround(e.time * 1000) % 10 == 1;
    e.time += is_action ? 1.015 : 1.0;  // actions after the next observation
  }
  write_bag("late_actions.bag", entries);
  DemoLoadReport report;
  const Demonstrations d =
      load_demo_bags({path("late_actions.bag")}, "hopper", &report);
  ASSERT_EQ(d.episodes.size(), 1u);
  ASSERT_EQ(d.episodes[0].length(), 5);
  for (int t = 0; t < 5; ++t) {
    EXPECT_EQ(d.episodes[0].actions(t, 0), -(1000.0 + t)) << "step " << t;
  }
  EXPECT_TRUE(report.warnings.empty());
}

TEST_F(DemoBagTest, SeveralBagsCombineAndOptionLabelsAreKept) {
  write_bag("one.bag", episode(1, 4, 1.0, 2));
  write_bag("two.bag", join({episode(1, 3, 1.0, 0), episode(2, 6, 2.0, 1)}));
  const Demonstrations d = load_demo_bags({path("one.bag"), path("two.bag")});
  ASSERT_EQ(d.episodes.size(), 3u);
  EXPECT_EQ(d.steps(), 13u);
  EXPECT_TRUE(d.annotated());
  EXPECT_DOUBLE_EQ(d.label_coverage(), 1.0);
  EXPECT_EQ(d.episodes[0].options, (std::vector<int>{2, 2, 2, 2}));
  EXPECT_EQ(d.episodes[2].options.front(), 1);
}

TEST_F(DemoBagTest, IncompleteGappedRepeatedAndEmptyEpisodesAreReported) {
  auto gapped = episode(3, 6, 3.0);
  gapped.erase(gapped.begin() + 4);  // drops the observation of step 2
  auto repeated = episode(4, 3, 4.0);
  repeated.push_back(repeated.front());  // the simulator's resend
  auto unanswered = episode(5, 4, 5.0);
  unanswered.erase(unanswered.begin() + 1);  // the action of step 0 was lost
  write_bag("mixed.bag",
            join({episode(1, 5, 1.0), episode(2, 4, 2.0, -1, false), gapped,
                  repeated, unanswered, episode(6, 0, 6.0)}));
  DemoLoadReport report;
  const Demonstrations d = load_demo_bags({path("mixed.bag")}, "", &report);
  EXPECT_EQ(d.episodes.size(), 2u);
  EXPECT_EQ(report.incomplete_dropped, 1);
  EXPECT_EQ(report.gaps_dropped, 1);
  EXPECT_EQ(report.repeats_dropped, 1);
  EXPECT_EQ(report.unanswered_dropped, 1);
  EXPECT_EQ(report.empty_dropped, 1);  // terminal at step 0
  EXPECT_EQ(report.warnings.size(), 4u);
}

TEST_F(DemoBagTest, UnstampedActionsAreTheOnesHeldAtTheNextObservation) {
  // Unstamped actions, as rostopic pub or a joystick node would send them.
  std::vector<Entry> unstamped;
  for (int t = 0; t <= 3; ++t) {
    Observation o;
    o.header.stamp = ros::Time(1.0 + t * 0.01);
    o.episode = 1;
    o.step = t;
    o.observation.assign(kObs, t);
    o.truncated = t == 3;
    unstamped.push_back(
        {1.0 + t * 0.01,
         [o](DemoBagWriter& w, const ros::Time& at) { w.write(at, o); }});
  }
  Action held;
  held.action.assign(kAct, 0.5);
  held.option = -1;
  unstamped.push_back({0.9, [held](DemoBagWriter& w, const ros::Time& at) {
                         w.write(at, held);
                       }});
  Action later = held;
  later.action.assign(kAct, -0.5);
  unstamped.push_back({1.015, [later](DemoBagWriter& w, const ros::Time& at) {
                         w.write(at, later);
                       }});
  write_bag("teleop.bag", unstamped);
  const Demonstrations d = load_demo_bags({path("teleop.bag")});
  ASSERT_EQ(d.episodes.size(), 1u);
  EXPECT_EQ(d.episodes[0].actions(0, 0), 0.5);  // held since before the episode
  EXPECT_EQ(d.episodes[0].actions(1, 0),
            -0.5);  // arrived between steps 1 and 2
  EXPECT_EQ(d.episodes[0].actions(2, 0), -0.5);
  EXPECT_FALSE(d.episodes[0].terminated);
}
TEST_F(DemoBagTest, BadBagsAreRefusedNamingFileAndProblem) {
  EXPECT_NE(load_error({path("missing.bag")}).find("cannot read bag"),
            std::string::npos);
  std::ofstream(path("garbage.bag")) << "not a bag at all";
  EXPECT_NE(load_error({path("garbage.bag")}).find("garbage.bag"),
            std::string::npos);

  // A recording that did not finish (BAG.active): read as it is, and named
  // when BAG itself is asked for.
  write_bag("open.bag", episode(1, 3, 1.0), true, /*close=*/false);
  EXPECT_EQ(load_demo_bags({path("open.bag.active")}, "hopper").episodes.size(),
            1u);
  // Reindexed (what a user does with a killed recording), it still loads:
  // no refusal by its name.
  const test::CommandResult reindex =
      test::run_command("rosbag reindex " + path("open.bag.active") + " 2>&1");
  ASSERT_EQ(reindex.status, 0) << reindex.output;
  EXPECT_EQ(load_demo_bags({path("open.bag.active")}, "hopper").episodes.size(),
            1u);
  const std::string missing = load_error({path("open.bag")});
  EXPECT_NE(missing.find("'" + path("open.bag.active") + "' exists"),
            std::string::npos)
      << missing;
  // One whose recorder was killed before its index: reindex, then load.
  {
    write_bag("killed.bag", join({episode(1, 50, 1.0), episode(2, 50, 2.0)}));
    std::ifstream in(path("killed.bag"), std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    std::ofstream(path("killed.bag.active"), std::ios::binary)
        << bytes.substr(0, bytes.size() / 2);
  }
  const std::string killed = load_error({path("killed.bag.active")});
  EXPECT_NE(killed.find("whose recorder was killed"), std::string::npos)
      << killed;
  EXPECT_NE(killed.find("run `rosbag reindex " + path("killed.bag.active") +
                        "`, then load it again"),
            std::string::npos)
      << killed;

  write_bag("whole.bag", join({episode(1, 50, 1.0), episode(2, 50, 2.0)}));
  std::ifstream in(path("whole.bag"), std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  std::ofstream(path("cut.bag"), std::ios::binary)
      << bytes.substr(0, bytes.size() / 2);
  const std::string cut = load_error({path("cut.bag")});
  EXPECT_NE(cut.find("rosbag reindex"), std::string::npos) << cut;

  write_bag("noinfo.bag", episode(1, 3, 1.0), /*with_info=*/false);
  EXPECT_NE(load_error({path("noinfo.bag")}).find("no 'demo_info'"),
            std::string::npos);
  std::vector<Entry> no_actions;
  for (auto& e : episode(1, 3, 1.0)) {
    if (static_cast<int>(std::round(e.time * 1000)) % 10 == 0)
      no_actions.push_back(e);
  }
  write_bag("noactions.bag", no_actions);
  EXPECT_NE(load_error({path("noactions.bag")}).find("no 'action' messages"),
            std::string::npos);
  EXPECT_NE(
      load_error({path("whole.bag")}, "walker2d").find("expected walker2d"),
      std::string::npos);
}

TEST_F(DemoBagTest, WrongLengthsAndNonFiniteValuesAreRefused) {
  auto short_obs = episode(1, 3, 1.0);
  Observation o;
  o.header.stamp = ros::Time(1.01);
  o.episode = 1;
  o.step = 1;
  o.observation.assign(kObs - 1, 0.0);
  short_obs[2] = {
      1.01, [o](DemoBagWriter& w, const ros::Time& at) { w.write(at, o); }};
  write_bag("short.bag", short_obs);
  const std::string message = load_error({path("short.bag")});
  EXPECT_NE(message.find(
                "episode 1, step 1: observation has 10 values; hopper has 11"),
            std::string::npos)
      << message;

  auto nan_obs = episode(1, 3, 1.0);
  o.observation.assign(kObs, std::nan(""));
  nan_obs[2] = {1.01,
                [o](DemoBagWriter& w, const ros::Time& at) { w.write(at, o); }};
  write_bag("nan.bag", nan_obs);
  EXPECT_NE(load_error({path("nan.bag")}).find("non-finite"),
            std::string::npos);
}

TEST_F(DemoBagTest, BagsOfDifferentTasksDoNotCombine) {
  write_bag("hopper.bag", episode(1, 3, 1.0));
  {
    DemoBagWriter w(path("walker.bag"));
    DemoInfo walker = info("walker2d");
    walker.observation_dim = 17;
    walker.action_dim = 6;
    w.write(ros::Time(0.5), walker);
    Observation o;
    o.episode = 1;
    o.observation.assign(17, 0.0);
    w.write(ros::Time(1.0), o);
    o.step = 1;
    o.terminated = true;
    w.write(ros::Time(1.1), o);
    Action a;
    a.action.assign(6, 0.0);
    w.write(ros::Time(1.05), a);
    w.close();
  }
  EXPECT_NE(load_error({path("hopper.bag"), path("walker.bag")})
                .find("cannot combine demonstrations of walker2d"),
            std::string::npos);
}

TEST_F(DemoBagTest, ImportedReferenceDemonstrationsKeepTheirNumbers) {
  const std::string reference = test::reference_dir();
  if (reference.empty())
    GTEST_SKIP() << "reference folder absent: import not checked";
  const std::string bag = path("hopper_ref.bag");
  const std::string command = std::string(HAIRL_IMPORT_TOOL) + " " + reference +
                              "/hierairl/Hopper-v2_sample.torch " + bag +
                              " --models " + HAIRL_MODEL_DIR + " 2>&1";
  const test::CommandResult run = test::run_command(command);
  const std::string& text = run.output;
  ASSERT_EQ(run.status, 0) << text;
  EXPECT_NE(
      text.find(
          "13 trajectories, 10959 steps of hopper, return 3139.85 +- 712.02"),
      std::string::npos)
      << text;
  const Demonstrations d = load_demo_bags({bag}, "hopper");
  ASSERT_EQ(d.episodes.size(), 13u);
  EXPECT_EQ(d.steps(), 10959u);
  double mean = 0, var = 0;
  for (const auto& e : d.episodes) mean += e.total_reward() / 13;
  for (const auto& e : d.episodes)
    var += std::pow(e.total_reward() - mean, 2) / 13;
  EXPECT_NEAR(mean, 3139.85, 0.005);
  EXPECT_NEAR(std::sqrt(var), 712.02, 0.005);
  int truncated = 0;
  for (const auto& e : d.episodes) truncated += !e.terminated;
  EXPECT_EQ(truncated, 8);  // the eight 1000-step trajectories
  EXPECT_FALSE(d.annotated());
  // An existing bag is kept unless --force.
  const test::CommandResult again = test::run_command(command);
  EXPECT_NE(again.status, 0);
  EXPECT_NE(again.output.find("exists; pass --force to replace it"),
            std::string::npos)
      << again.output;
  EXPECT_EQ(load_demo_bags({bag}, "hopper").steps(), 10959u);
}

TEST_F(DemoBagTest, ImportRefusesABadFileInOneLine) {
  const std::string bad = path("bad.torch");
  std::ofstream(bad) << "not a pickle";
  const test::CommandResult run = test::run_command(
      std::string(HAIRL_IMPORT_TOOL) + " " + bad + " " + path("out.bag") +
      " --task hopper --models " + HAIRL_MODEL_DIR + " 2>&1");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("is not a torch.save pickle LibTorch can read"),
            std::string::npos)
      << run.output;
  // One line, no LibTorch backtrace.
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1)
      << run.output;
}

}  // namespace
}  // namespace hairl
