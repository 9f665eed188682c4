#include "hairl/sim/pacer.h"

#include <stdexcept>
#include <string>

namespace hairl {

Pacer::Pacer(double dt, double real_time_factor, Clock::time_point start)
    : due_(start) {
  if (!(dt > 0) || !(real_time_factor >= 0)) {
    throw std::invalid_argument(
        "a pace needs dt > 0 and real_time_factor >= 0; got dt " +
        std::to_string(dt) + ", real_time_factor " +
        std::to_string(real_time_factor));
  }
  period_ = real_time_factor == 0.0
                ? Clock::duration::zero()
                : std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(dt / real_time_factor));
}

Pacer::Clock::time_point Pacer::next(Clock::time_point now) {
  due_ += period_;
  if (now - due_ > kMaxLag) due_ = now;
  return due_;
}

}  // namespace hairl
