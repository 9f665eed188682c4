// sim_node's realtime pace: one env step per dt / real_time_factor of
// steady time. ROS-free, so that its rules have tests of their own.
#pragma once

#include <chrono>

namespace hairl {

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;

  // Steps of `dt` simulated seconds at `real_time_factor` times real time;
  // a factor of 0 is as fast as possible. Throws std::invalid_argument for
  // dt <= 0 or a negative factor.
  Pacer(double dt, double real_time_factor, Clock::time_point start);

  bool unpaced() const { return period_ == Clock::duration::zero(); }
  // When the step after one that ended at `now` is due. After a stall of
  // more than kMaxLag the pace goes on from `now` instead of catching up
  // in a burst.
  Clock::time_point next(Clock::time_point now);
  // After a pause: the next step is due one period after `now`.
  void restart(Clock::time_point now) { due_ = now; }

  static constexpr std::chrono::milliseconds kMaxLag{250};

 private:
  Clock::duration period_;
  Clock::time_point due_;
};

}  // namespace hairl
