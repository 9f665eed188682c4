#include "maze_ant.h"

#include <cmath>

namespace hairl::maze_ant {

namespace {
constexpr double kPositionNoise = 0.1;  // uniform half-width on qpos
constexpr double kVelocityNoise = 0.1;  // normal deviation on qvel
}  // namespace

void randomize(mjData& data, Rng& rng) {
  for (int i = 0; i < kQpos; ++i) {
    data.qpos[i] += rng.uniform(-kPositionNoise, kPositionNoise);
  }
  for (int i = 0; i < kQvel; ++i) {
    data.qvel[i] += rng.normal(0.0, kVelocityNoise);
  }
}

double planar_distance(const double* xy, const double* goal) {
  const double dx = xy[0] - goal[0], dy = xy[1] - goal[1];
  return std::sqrt(dx * dx + dy * dy);
}

double action_squared(const double* a) {
  // numpy sums 8 values in 8 accumulators, then pairwise.
  return ((a[0] * a[0] + a[1] * a[1]) + (a[2] * a[2] + a[3] * a[3])) +
         ((a[4] * a[4] + a[5] * a[5]) + (a[6] * a[6] + a[7] * a[7]));
}

bool upright(const mjData& data, double low, double high) {
  for (int i = 0; i < kQpos; ++i) {
    if (!std::isfinite(data.qpos[i])) return false;
  }
  for (int i = 0; i < kQvel; ++i) {
    if (!std::isfinite(data.qvel[i])) return false;
  }
  const double z = data.qpos[2];
  return z > low && z < high;
}

}  // namespace hairl::maze_ant
