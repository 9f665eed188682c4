#include "tasks.h"

#include <functional>
#include <map>
#include <stdexcept>

namespace hairl {

namespace {
using Factory = std::function<std::unique_ptr<Task>(const TaskOptions&)>;

// One line per task.
const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> factories = {
      {"ant", make_ant},
      {"antgoal", make_antgoal},
      {"antgoal_disabled", make_antgoal_disabled},
      {"antpush", make_antpush},
      {"hopper", make_hopper},
      {"hopper_heavy_torso", make_hopper_heavy_torso},
      {"patrol", make_patrol},
      {"walker2d", make_walker2d},
  };
  return factories;
}
}  // namespace

std::vector<std::string> task_names() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

std::unique_ptr<Task> make_task(const std::string& name,
                                const TaskOptions& options) {
  const auto found = registry().find(name);
  if (found == registry().end()) {
    std::string known;
    for (const auto& n : task_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown task '" + name +
                                "'; expected one of: " + known);
  }
  return found->second(options);
}

std::string task_with_sizes(const std::string& task, int observations,
                            int actions) {
  return task + " (" + std::to_string(observations) + " observations, " +
         std::to_string(actions) + " actions)";
}

bool same_base_task(const std::string& a, const std::string& b) {
  return make_task(a)->base_task() == make_task(b)->base_task();
}

}  // namespace hairl
