// Running a program from a test: its exit status and everything it printed.
#pragma once

#include <cstdio>
#include <string>

namespace hairl::test {

struct CommandResult {
  int status = -1;     // pclose's status; -1 when the command did not start
  std::string output;  // stdout (and stderr where the command redirects it)
};

inline CommandResult run_command(const std::string& command) {
  CommandResult result;
  FILE* out = popen(command.c_str(), "r");
  if (out == nullptr) return result;
  char buffer[512];
  while (fgets(buffer, sizeof(buffer), out)) result.output += buffer;
  result.status = pclose(out);
  return result;
}

}  // namespace hairl::test
