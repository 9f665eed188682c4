// sim_node's rules, ROS-free: the realtime pace and lockstep's stale-action
// guard.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>

#include "hairl/sim/pacer.h"
#include "hairl/sim/stale_actions.h"

namespace hairl {
namespace {

using std::chrono::milliseconds;

TEST(Pacer, StepsEveryDtOverTheRealTimeFactor) {
  const Pacer::Clock::time_point start{};
  Pacer pacer(0.01, 0.5, start);  // 10 ms steps at half speed: 20 ms
  EXPECT_FALSE(pacer.unpaced());
  EXPECT_EQ(pacer.next(start + milliseconds(3)), start + milliseconds(20));
  // A step that ran late is made up by the next, up to the lag limit.
  EXPECT_EQ(pacer.next(start + milliseconds(35)), start + milliseconds(40));
  EXPECT_EQ(pacer.next(start + milliseconds(41)), start + milliseconds(60));
}

TEST(Pacer, AStallRestartsThePaceInsteadOfABurst) {
  const Pacer::Clock::time_point start{};
  Pacer pacer(0.01, 1.0, start);
  // 300 ms late: beyond kMaxLag, the next step is due now, not 30 at once.
  const auto late = start + milliseconds(310);
  EXPECT_EQ(pacer.next(late), late);
  EXPECT_EQ(pacer.next(late), late + milliseconds(10));
  // 200 ms late is caught up.
  Pacer catching(0.01, 1.0, start);
  EXPECT_EQ(catching.next(start + milliseconds(210)), start + milliseconds(10));
  // After a pause the pace starts again from its end.
  pacer.restart(start + milliseconds(1000));
  EXPECT_EQ(pacer.next(start + milliseconds(1001)), start + milliseconds(1010));
}

TEST(Pacer, FactorZeroIsUnpacedAndBadSettingsAreRefused) {
  EXPECT_TRUE(Pacer(0.01, 0.0, {}).unpaced());
  EXPECT_THROW(Pacer(0.0, 1.0, {}), std::invalid_argument);
  EXPECT_THROW(Pacer(0.01, -1.0, {}), std::invalid_argument);
}

TEST(StaleActionGuard, TakesAnswersToTheCurrentObservationOnly) {
  StaleActionGuard guard;
  EXPECT_TRUE(guard.accepts(0));     // unstamped: always
  EXPECT_FALSE(guard.accepts(100));  // before any observation
  guard.observed(100);
  EXPECT_TRUE(guard.accepts(100));
  EXPECT_FALSE(guard.accepts(90));   // answers an earlier observation
  guard.observed(200);               // the step published the next one
  EXPECT_FALSE(guard.accepts(100));  // a second answer to the old one
  EXPECT_TRUE(guard.accepts(200));
  EXPECT_TRUE(guard.accepts(0));
  EXPECT_EQ(guard.current(), 200u);
}

}  // namespace
}  // namespace hairl
