// A demo recording while it runs: which episodes it counts and writes when
// actions come late, are lost, or the simulator restarts. No ROS master needed.

#include <gtest/gtest.h>

#include <set>

#include "demo_bag_fixture.h"
#include "hairl/ros/demo_bag.h"
#include "hairl/ros/demo_recording.h"

namespace hairl {
namespace {

using test::DemoBagTest;
using test::Entry;
using test::join;
using test::kAct;
using test::kObs;

// Observation `t` of episode `id` as these tests send it: stamped by episode
// and step, its values the step.
Observation step_observation(uint64_t id, int t, bool end) {
  Observation o;
  o.header.stamp = ros::Time(1.0 + id + t * 0.01);
  o.episode = id;
  o.step = t;
  o.reward = t == 0 ? 0.0 : 1.0;
  o.observation.assign(kObs, t);
  o.terminated = end;
  return o;
}

// The action answering `o`, every value `value`.
Action answer(const Observation& o, double value) {
  Action a;
  a.header.stamp = o.header.stamp;
  a.action.assign(kAct, value);
  return a;
}

// Actions travel on other connections than the observations and may come
// after an episode's terminal observation: the episode counts (and the
// recording keeps writing) once its last action is in, and is skipped when
// the next episode ends without it, so every counted episode reads back.
TEST_F(DemoBagTest, ARecordingCountsAnEpisodeOnceItsActionsAreIn) {
  const auto action = [](const Observation& o) {
    return answer(o, -static_cast<double>(o.step));
  };
  // Episode `id` of 3 steps, whose actions at the `late` steps come after
  // its end (those returned) and whose action at `lost` never comes.
  DemoRecording recording(path("late.bag"), info(), 2);
  const auto episode = [&](uint64_t id, std::set<int> late, int lost) {
    std::vector<Action> withheld;
    for (int t = 0; t < 3; ++t) {
      const Observation o = step_observation(id, t, false);
      recording.add(o);
      if (late.count(t)) {
        withheld.push_back(action(o));
      } else if (t != lost) {
        recording.add(action(o));
      }
    }
    recording.add(step_observation(id, 3, true));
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
  recording.add(step_observation(3, 0, false));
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
  const auto step = [&](uint64_t id, int t, bool end, bool answered) {
    const Observation o = step_observation(id, t, end);
    const bool completed = recording.add(o);
    if (answered) recording.add(answer(o, static_cast<double>(id)));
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
  const auto step = [&](uint64_t id, int t, bool end, bool answered) {
    const Observation o = step_observation(id, t, end);
    recording.add(o);
    if (answered) recording.add(answer(o, 0.0));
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

}  // namespace
}  // namespace hairl
