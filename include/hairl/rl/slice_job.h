// A rollout slice's work for one iteration as a self-contained job, for
// rollout workers in other processes or on other machines: the slice's state
// and the policy travel with it as bytes, and the slice's new state comes
// back with its rollout, so any worker (or the trainer itself) can run any
// slice, and a job lost with a dead worker is simply run again.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hairl/rl/rollout_slice.h"

namespace hairl {

// Bumped whenever a job's or a result's bytes change meaning: a worker
// refuses a job of another version.
constexpr uint32_t kSliceJobVersion = 1;

struct SliceJob {
  uint32_t version = kSliceJobVersion;
  std::string task;
  int first_env = 0;
  int envs = 0;
  int steps = 0;
  bool clip_actions = true;
  int argmax_envs = 0;
  std::string slice_state;  // the slice as it stands (slice_state_bytes)
  std::string policy;       // policy_checkpoint_bytes
};

struct SliceJobResult {
  std::string rollout;      // encode_slice_rollout
  std::string slice_state;  // the slice after the rollout
};

std::string slice_state_bytes(const RolloutSlice& slice);
// Throws std::invalid_argument for bytes that are not this slice's state.
void load_slice_state(RolloutSlice& slice, const std::string& bytes);

std::string encode_slice_rollout(const SliceRollout& rollout);
// Throws std::invalid_argument for damaged bytes.
SliceRollout decode_slice_rollout(const std::string& bytes);

// The worker's side: runs jobs for any task whose model is in `model_dir`
// (models loaded once per task). run() throws std::invalid_argument naming
// what does not fit (another version, an unknown task, a policy of another
// task or sizes, damaged bytes), changing nothing.
class SliceWorker {
 public:
  explicit SliceWorker(std::string model_dir);
  SliceJobResult run(const SliceJob& job);

 private:
  struct TaskModel;
  const TaskModel& task_model(const std::string& task);

  std::string model_dir_;
  std::map<std::string, std::shared_ptr<const TaskModel>> models_;
};

// Where a rollout's slices may run besides the collector's own threads:
// given every slice's job, returns what it got back, indexed like the jobs;
// a job without a result (a dead or stalled worker) runs in the collector.
class SliceDispatcher {
 public:
  virtual ~SliceDispatcher() = default;
  // Whether run() would send anything now: jobs are not made without.
  virtual bool has_workers() = 0;
  virtual std::vector<std::optional<SliceJobResult>> run(
      const std::vector<SliceJob>& jobs) = 0;
};

}  // namespace hairl
