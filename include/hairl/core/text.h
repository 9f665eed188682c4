// Small string helpers (C++17 has no ends_with).
#pragma once

#include <string>

namespace hairl {

inline bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace hairl
