// Comparing rollouts in tests: every tensor (rollout_tensors()) and the
// finished episodes, exactly.
#pragma once

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hairl/rl/rollout.h"

namespace hairl::test {

inline void expect_same_rollouts(const Rollout& a, const Rollout& b) {
  for (const RolloutTensor& t : rollout_tensors()) {
    EXPECT_TRUE((a.*t.field).equal(b.*t.field)) << t.name;
  }
  EXPECT_EQ(a.episode_returns, b.episode_returns);
  EXPECT_EQ(a.episode_lengths, b.episode_lengths);
}

}  // namespace hairl::test
