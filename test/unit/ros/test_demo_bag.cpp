// Demonstration bags: writing, reading back whatever the message order, and
// a clear error or warning for every kind of bad bag. No ROS master needed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>

#include "../../command.h"
#include "../test_helpers.h"
#include "hairl/ros/bag_poses.h"
#include "hairl/ros/demo_bag.h"
#include "hairl/ros/demo_recording.h"

namespace hairl {
namespace {

constexpr int kObs = 11, kAct = 3;

// One message to write, at a bag time.
struct Entry {
  double time;
  std::function<void(DemoBagWriter&, const ros::Time&)> write;
};

class DemoBagTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "hairl_bags_" + std::to_string(::getpid());
    ::mkdir(dir_.c_str(), 0755);
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  static DemoInfo info(const std::string& task = "hopper") {
    DemoInfo i;
    i.task = task;
    i.observation_dim = kObs;
    i.action_dim = kAct;
    i.dt = 0.008;
    return i;
  }
  // Messages of one lockstep episode of `length` steps; values encode
  // (episode, step) so the test can check where each row came from.
  static std::vector<Entry> episode(uint64_t id, int length, double start,
                                    int option = -1, bool end = true) {
    std::vector<Entry> out;
    for (int t = 0; t <= length; ++t) {
      Observation o;
      o.header.stamp = ros::Time(start + t * 0.01);
      o.episode = id;
      o.step = t;
      o.reward = t == 0 ? 0.0 : 1.0;
      o.observation.assign(kObs, id * 1000.0 + t);
      o.terminated = end && t == length;
      const double time = start + t * 0.01;
      out.push_back({time, [o](DemoBagWriter& w, const ros::Time& at) {
                       w.write(at, o);
                     }});
      if (t < length) {
        Action a;
        a.header.stamp = o.header.stamp;
        a.action.assign(kAct, -(id * 1000.0 + t));
        a.option = option;
        out.push_back(
            {time + 0.001,
             [a](DemoBagWriter& w, const ros::Time& at) { w.write(at, a); }});
      }
    }
    return out;
  }
  void write_bag(const std::string& name, std::vector<Entry> entries,
                 bool with_info = true, bool close = true) {
    DemoBagWriter writer(path(name));
    if (with_info) writer.write(ros::Time(0.5), info());
    for (const auto& e : entries) e.write(writer, ros::Time(e.time));
    if (close) writer.close();
  }
  std::string load_error(const std::vector<std::string>& bags,
                         const std::string& task = "") {
    try {
      load_demo_bags(bags, task);
    } catch (const DemoBagError& e) {
      return e.what();
    }
    return "(no error)";
  }
  std::string dir_;
};

std::vector<Entry> join(std::vector<std::vector<Entry>> parts) {
  std::vector<Entry> all;
  for (auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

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

// Actions travel on other connections than the observations and may come
// after an episode's terminal observation: the episode counts (and the
// recording keeps writing) once its last action is in, and is skipped when
// the next episode ends without it, so every counted episode reads back.
TEST_F(DemoBagTest, ARecordingCountsAnEpisodeOnceItsActionsAreIn) {
  const auto observation = [](uint64_t id, int t, bool end) {
    Observation o;
    o.header.stamp = ros::Time(1.0 + id + t * 0.01);
    o.episode = id;
    o.step = t;
    o.reward = t == 0 ? 0.0 : 1.0;
    o.observation.assign(kObs, t);
    o.terminated = end;
    return o;
  };
  const auto action = [](const Observation& o) {
    Action a;
    a.header.stamp = o.header.stamp;
    a.action.assign(kAct, -static_cast<double>(o.step));
    return a;
  };
  // Episode `id` of 3 steps, whose actions at the `late` steps come after
  // its end (those returned) and whose action at `lost` never comes.
  DemoRecording recording(path("late.bag"), info(), 2);
  const auto episode = [&](uint64_t id, std::set<int> late, int lost) {
    std::vector<Action> withheld;
    for (int t = 0; t < 3; ++t) {
      const Observation o = observation(id, t, false);
      recording.add(o);
      if (late.count(t)) {
        withheld.push_back(action(o));
      } else if (t != lost) {
        recording.add(action(o));
      }
    }
    recording.add(observation(id, 3, true));
    return withheld;
  };
  episode(0, {}, 1);                  // lost a middle action
  EXPECT_EQ(recording.skipped(), 0);  // not yet known
  const std::vector<Action> late_middle = episode(1, {1}, -1);
  EXPECT_EQ(recording.skipped(), 1);  // episode 0, once episode 1 has ended
  EXPECT_EQ(recording.episodes(), 0);
  EXPECT_TRUE(recording.add(late_middle[0]));  // completes episode 1
  EXPECT_EQ(recording.episodes(), 1);
  EXPECT_EQ(recording.last_episode().id, 1u);
  EXPECT_EQ(recording.last_episode().steps, 3u);
  const std::vector<Action> late_last = episode(2, {2}, -1);
  EXPECT_EQ(recording.episodes(), 1);
  EXPECT_FALSE(recording.done());
  // The next episode starts before the last action is in: held back, and
  // dropped once that action completes the recording.
  recording.add(observation(3, 0, false));
  EXPECT_TRUE(recording.add(late_last[0]));
  EXPECT_EQ(recording.episodes(), 2);
  EXPECT_EQ(recording.last_episode().id, 2u);
  EXPECT_EQ(recording.skipped(), 1);
  EXPECT_EQ(recording.steps(), 6u);
  EXPECT_TRUE(recording.done());
  recording.close();
  DemoLoadReport report;
  const Demonstrations demos = load_demo_bags({path("late.bag")}, "", &report);
  ASSERT_EQ(demos.episodes.size(), 2u);
  EXPECT_EQ(demos.episodes[0].length(), 3);
  EXPECT_DOUBLE_EQ(demos.episodes[0].actions(1, 0), -1.0);
  EXPECT_DOUBLE_EQ(demos.episodes[1].actions(2, 0), -2.0);
  EXPECT_EQ(report.unanswered_dropped, 1);  // episode 0
  EXPECT_EQ(report.incomplete_dropped, 0);  // nothing of episode 3
}

// Held back after the last wanted episode, the next one's messages are
// written after all when an action of that episode never comes.
TEST_F(DemoBagTest, ARecordingWhoseLastActionIsLostTakesTheNextEpisode) {
  DemoRecording recording(path("lost_last.bag"), info(), 1);
  const auto step = [&](uint64_t id, int t, bool end, bool answer) {
    Observation o;
    o.header.stamp = ros::Time(1.0 + id + t * 0.01);
    o.episode = id;
    o.step = t;
    o.observation.assign(kObs, t);
    o.terminated = end;
    const bool completed = recording.add(o);
    if (answer) {
      Action a;
      a.header.stamp = o.header.stamp;
      a.action.assign(kAct, static_cast<double>(id));
      recording.add(a);
    }
    return completed;
  };
  step(1, 0, false, true);
  step(1, 1, false, false);  // its action is lost
  step(1, 2, true, false);
  for (int t = 0; t < 2; ++t) step(2, t, false, true);
  EXPECT_FALSE(recording.done());
  EXPECT_TRUE(step(2, 2, true, false));
  EXPECT_TRUE(recording.done());
  EXPECT_EQ(recording.skipped(), 1);
  recording.close();
  const Demonstrations demos = load_demo_bags({path("lost_last.bag")});
  ASSERT_EQ(demos.episodes.size(), 1u);
  EXPECT_EQ(demos.episodes[0].length(), 2);
  EXPECT_DOUBLE_EQ(demos.episodes[0].actions(0, 0), 2.0);
}

// A recorder left running for hours keeps only the actions of the episodes
// under way, including those answering an episode it joined part-way.
TEST_F(DemoBagTest, ARecordingHoldsOnlyTheActionsOfEpisodesUnderWay) {
  DemoRecording recording(path("long.bag"), info(), 0);
  const auto step = [&](uint64_t id, int t, bool end, bool answer) {
    Observation o;
    o.header.stamp = ros::Time(1.0 + id + t * 0.01);
    o.episode = id;
    o.step = t;
    o.observation.assign(kObs, t);
    o.terminated = end;
    recording.add(o);
    if (!answer) return;
    Action a;
    a.header.stamp = o.header.stamp;
    a.action.assign(kAct, 0.0);
    recording.add(a);
  };
  for (int t = 5; t < 10; ++t) step(0, t, false, true);  // joined part-way
  EXPECT_EQ(recording.held_actions(), 5u);
  for (uint64_t id = 1; id <= 20; ++id) {
    for (int t = 0; t < 10; ++t) step(id, t, false, true);
    EXPECT_EQ(recording.held_actions(), id == 1 ? 15u : 10u);
    step(id, 10, true, false);
    EXPECT_EQ(recording.held_actions(), 0u);
  }
  EXPECT_EQ(recording.episodes(), 20);
  recording.close();
}

// A simulator restarted mid-recording starts its clock and its episode ids
// again: its episode 1 is not the first run's episode 1.
TEST_F(DemoBagTest, ASimulatorRestartDoesNotMergeEpisodes) {
  std::vector<Entry> second = episode(1, 5, 1.0);
  for (Entry& e : second) e.time += 10.0;  // recorded later, same stamps
  write_bag("restart.bag", join({episode(1, 3, 1.0), second}));
  DemoLoadReport report;
  const Demonstrations d =
      load_demo_bags({path("restart.bag")}, "hopper", &report);
  ASSERT_EQ(d.episodes.size(), 2u);
  EXPECT_EQ(d.episodes[0].length(), 3);
  EXPECT_EQ(d.episodes[1].length(), 5);
  // Each step keeps its own run's action.
  EXPECT_EQ(d.episodes[1].actions(4, 0), -(1000.0 + 4));
  EXPECT_NE(d.episodes[1].source.find("@2"), std::string::npos);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("spans 2 simulator runs"),
            std::string::npos);
}

// The recorder may log an action before the observation it answers (two
// connections); after a restart it still belongs to the new run.
TEST_F(DemoBagTest, ARestartedRunKeepsActionsLoggedBeforeTheirObservations) {
  std::vector<Entry> second = episode(1, 5, 1.0);
  for (size_t i = 0; i < second.size(); ++i) {
    second[i].time += 10.0 - (i % 2 == 1 ? 0.002 : 0.0);  // odd: actions
  }
  write_bag("restart_early.bag", join({episode(1, 3, 1.0), second}));
  const Demonstrations d =
      load_demo_bags({path("restart_early.bag")}, "hopper");
  ASSERT_EQ(d.episodes.size(), 2u);
  EXPECT_EQ(d.episodes[1].length(), 5);
  EXPECT_EQ(d.episodes[1].actions(0, 0), -1000.0);
  EXPECT_EQ(d.episodes[1].actions(4, 0), -(1000.0 + 4));
}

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
