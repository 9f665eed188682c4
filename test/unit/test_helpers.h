// What several test files need: paths to the package's models and to the
// optional reference data, a file's text.
#pragma once

#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "hairl/sim/env.h"

namespace hairl::test {

// The whole file ("" when it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline std::string model_path(const std::string& file) {
  return std::string(HAIRL_MODEL_DIR) + "/" + file;
}

// The shared reference folder, or "" when it is absent (tests then skip).
// HAIRL_REFERENCE_DIR in the environment overrides the configured path.
inline std::string reference_dir() {
  const char* env = std::getenv("HAIRL_REFERENCE_DIR");
  const std::string dir = env ? env : HAIRL_REFERENCE_DIR;
  struct stat info;
  return stat(dir.c_str(), &info) == 0 && S_ISDIR(info.st_mode) ? dir : "";
}

struct TaskFixture {
  std::shared_ptr<const Task> task;
  ModelPtr model;
};

inline TaskFixture load_task(const std::string& name) {
  TaskFixture f;
  f.task = make_task(name);
  f.model = load_model(model_path(f.task->model_file()));
  return f;
}

// A task with its own mjData whose state a test sets by hand, for checking
// observations, rewards and terminations on chosen states.
struct Scene {
  explicit Scene(const std::string& name) : fixture(load_task(name)) {
    data = mj_makeData(fixture.model.get());
    mj_forward(fixture.model.get(), data);
  }
  ~Scene() { mj_deleteData(data); }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  const Task& task() const { return *fixture.task; }
  const mjModel& model() const { return *fixture.model; }
  // The base moved to (x, y) (a free joint's or the first two qpos), with
  // the positions it implies recomputed.
  void place(double x, double y) {
    data->qpos[0] = x;
    data->qpos[1] = y;
    mj_forward(fixture.model.get(), data);
  }
  std::vector<double> observe() const {
    std::vector<double> obs(task().observation_size(model()));
    task().observe(model(), *data, obs.data());
    return obs;
  }
  // Whether a zero action from this state ends the episode (the reward's
  // progress measured from here, so only the termination matters).
  bool terminated(double dt) const {
    const std::vector<double> zero(model().nu, 0.0);
    return task()
        .outcome(model(), *data, task().progress(model(), *data), zero.data(),
                 dt)
        .terminated;
  }
  TaskFixture fixture;
  mjData* data;
};

}  // namespace hairl::test
