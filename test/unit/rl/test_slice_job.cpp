// Rollout slices as jobs for workers: a job run through bytes by a
// SliceWorker equals the slice run in process, a collector whose
// dispatcher loses or damages some jobs runs them itself, and a worker
// refuses what does not fit by name.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "../test_helpers.h"
#include "hairl/io/checkpoint.h"
#include "hairl/rl/collector.h"
#include "hairl/rl/slice_job.h"
#include "rollout_fixtures.h"

namespace hairl {
namespace {

Policy small_hopper_policy() {
  torch::manual_seed(3);
  PolicyConfig config;
  config.options = 2;
  config.actor_hidden = {16};
  config.critic_hidden = {16};
  return make_policy(11, 3, config);
}

// Runs jobs through a SliceWorker, as a worker node does, except the ones
// `lost` names (a dead worker) and the ones `damaged` names (a result cut
// short on the way).
class TestDispatcher : public SliceDispatcher {
 public:
  std::vector<int> lost, damaged;
  int runs = 0;
  bool has_workers() override { return true; }
  std::vector<std::optional<SliceJobResult>> run(
      const std::vector<SliceJob>& jobs) override {
    std::vector<std::optional<SliceJobResult>> results(jobs.size());
    for (size_t i = 0; i < jobs.size(); ++i) {
      if (std::count(lost.begin(), lost.end(), i)) continue;
      results[i] = worker_.run(jobs[i]);
      ++runs;
      if (std::count(damaged.begin(), damaged.end(), i)) {
        results[i]->rollout.resize(results[i]->rollout.size() / 2);
      }
    }
    return results;
  }

 private:
  SliceWorker worker_{HAIRL_MODEL_DIR};
};

TEST(SliceJob, WorkersGiveTheInProcessRolloutEvenWhenSomeFail) {
  const test::TaskFixture f = test::load_task("hopper");
  Policy here = small_hopper_policy(), there = small_hopper_policy();
  Collector in_process(f.model, f.task, 6, 2, 11);
  Collector dispatched(f.model, f.task, 6, 2, 11);
  TestDispatcher dispatcher;
  dispatched.set_dispatcher(&dispatcher);
  for (int iteration = 0; iteration < 3; ++iteration) {
    SCOPED_TRACE("iteration " + std::to_string(iteration));
    // Iteration 1 loses slice 0 and damages slice 2: both run here.
    dispatcher.lost = iteration == 1 ? std::vector<int>{0} : std::vector<int>{};
    dispatcher.damaged =
        iteration == 1 ? std::vector<int>{2} : std::vector<int>{};
    const Rollout a = in_process.collect(*here, 120, true, true, 3);
    const Rollout b = dispatched.collect(*there, 120, true, true, 3);
    test::expect_same_rollouts(a, b);
  }
  EXPECT_EQ(dispatcher.runs, 3 + 2 + 3);
  // The normalisers took in the same observations.
  const torch::Tensor probe = torch::ones({1, 11});
  EXPECT_TRUE(here->normalize(probe).equal(there->normalize(probe)));
}

TEST(SliceJob, AWorkerRefusesWhatDoesNotFitByName) {
  const test::TaskFixture f = test::load_task("hopper");
  Policy policy = small_hopper_policy();
  RolloutSlice slice(f.model, f.task, 0, 2, 5);
  SliceJob good;
  good.task = "hopper";
  good.envs = 2;
  good.steps = 5;
  good.slice_state = slice_state_bytes(slice);
  good.policy = policy_checkpoint_bytes("hopper", *policy, 0);
  SliceWorker worker(HAIRL_MODEL_DIR);
  EXPECT_NO_THROW(worker.run(good));

  auto refusal = [&](SliceJob job) {
    try {
      worker.run(job);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  SliceJob job = good;
  job.version = kSliceJobVersion + 1;
  EXPECT_NE(refusal(job).find("format version"), std::string::npos)
      << refusal(job);
  job = good;
  job.task = "cheetah";
  EXPECT_NE(refusal(job).find("cheetah"), std::string::npos) << refusal(job);
  job = good;
  job.task = "walker2d";  // a hopper policy
  EXPECT_NE(refusal(job).find("hopper"), std::string::npos) << refusal(job);
  job = good;
  job.policy.resize(job.policy.size() - 10);
  EXPECT_NE(refusal(job).find("truncated"), std::string::npos) << refusal(job);
  job = good;
  job.slice_state = "not a state";
  EXPECT_NE(refusal(job).find("slice"), std::string::npos) << refusal(job);
  job = good;
  job.envs = 3;  // the state holds 2
  EXPECT_NE(refusal(job).find("slice"), std::string::npos) << refusal(job);
  job = good;
  job.argmax_envs = 3;
  EXPECT_NE(refusal(job).find("argmax"), std::string::npos) << refusal(job);
}

}  // namespace
}  // namespace hairl
