#include "hairl/il/demonstrations.h"

#include <stdexcept>

namespace hairl {

size_t Demonstrations::steps() const {
  size_t total = 0;
  for (const auto& e : episodes) total += e.length();
  return total;
}

bool Demonstrations::annotated() const {
  if (episodes.empty()) return false;
  for (const auto& e : episodes) {
    if (e.options.empty()) return false;
  }
  return true;
}

double Demonstrations::label_coverage() const {
  const size_t total = steps();
  if (total == 0) return 0.0;
  size_t labelled = 0;
  for (const auto& e : episodes) labelled += e.options.size();
  return static_cast<double>(labelled) / total;
}

void Demonstrations::append(Demonstrations other) {
  if (episodes.empty() && task.empty()) {
    *this = std::move(other);
    return;
  }
  if (other.task != task || other.observation_size != observation_size ||
      other.action_size != action_size) {
    throw std::invalid_argument(
        "cannot combine demonstrations of " + other.task + " (" +
        std::to_string(other.observation_size) + " observations, " +
        std::to_string(other.action_size) + " actions) with " + task + " (" +
        std::to_string(observation_size) + ", " + std::to_string(action_size) +
        ")");
  }
  for (auto& e : other.episodes) episodes.push_back(std::move(e));
}

}  // namespace hairl
