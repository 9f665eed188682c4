#include <gtest/gtest.h>

#include <string>

#include "hairl/nn/threads.h"
#include "hairl/rl/evaluation.h"

namespace hairl {
namespace {

// A checkpoint's evaluation does not depend on the compute threads the
// process had before: a threaded forward pass of the batch of episodes
// moved AntPush's expert's mean return over these 20 episodes from 112.4
// (one thread) to 112.3 (two), and over 100 from 111.8 to 107.3.
TEST(Evaluation, ACheckpointsResultIsTheSameWhateverTheProcessThreads) {
  const std::string expert = HAIRL_MODEL_DIR "/../data/experts/antpush.pt";
  set_compute_threads(2);
  const CheckpointEvaluation after_two = evaluate_checkpoint(
      expert, HAIRL_MODEL_DIR, 20, 7, ActMode::kDeterministic, false);
  set_compute_threads(1);
  const CheckpointEvaluation after_one = evaluate_checkpoint(
      expert, HAIRL_MODEL_DIR, 20, 7, ActMode::kDeterministic, false);
  EXPECT_EQ(after_two.stats.returns, after_one.stats.returns);
  EXPECT_EQ(after_two.stats.lengths, after_one.stats.lengths);
}

}  // namespace
}  // namespace hairl
