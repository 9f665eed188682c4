// Command lines of the tools: numbers, refused naming their flag (std::stoi
// alone says only "stoi"), and the usage.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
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

// Whether the command line asks for the tool's usage: --help or -h anywhere.
inline bool asks_for_help(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 ||
        std::strcmp(argv[i], "-h") == 0) {
      return true;
    }
  }
  return false;
}

// The usage asked for: on stdout, and the exit status 0.
inline int show_usage(const char* usage) {
  std::fputs(usage, stdout);
  return 0;
}

// A command line the tool cannot run: the usage on stderr, exit status 2.
inline int refuse_with_usage(const char* usage) {
  std::fputs(usage, stderr);
  return 2;
}

}  // namespace hairl
