// What several test files need: paths to the package's models and to the
// optional reference data.
#pragma once

#include <sys/stat.h>

#include <cstdlib>
#include <string>

#include "hairl/sim/env.h"

namespace hairl::test {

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

}  // namespace hairl::test
