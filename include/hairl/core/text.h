// Small string helpers (C++17 has no ends_with).
#pragma once

#include <string>

namespace hairl {

// Up to the first line break: LibTorch's errors go on with a backtrace.
inline std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

inline bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace hairl
