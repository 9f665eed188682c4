// Command-line numbers for the tools: a bad value is refused naming its
// flag (std::stoi alone says only "stoi").
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hairl {

// The whole of `value` as an integer >= `min`; throws std::invalid_argument
// naming `flag` otherwise.
inline int64_t integer_argument(const std::string& flag,
                                const std::string& value, int64_t min = 0) {
  size_t used = 0;
  int64_t number = 0;
  try {
    number = std::stoll(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size() || number < min) {
    throw std::invalid_argument(
        flag + " is '" + value +
        "'; expected an integer >= " + std::to_string(min));
  }
  return number;
}

}  // namespace hairl
