#include "hairl/ros/launch_end.h"

#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>

namespace hairl {

bool end_launch() {
  const pid_t parent = getppid();
  std::ifstream in("/proc/" + std::to_string(parent) + "/cmdline");
  const std::string cmdline{std::istreambuf_iterator<char>(in),
                            std::istreambuf_iterator<char>()};
  // NUL-separated arguments: the interpreter, then the script.
  bool roslaunch = false;
  for (size_t start = 0; start < cmdline.size();) {
    size_t end = cmdline.find('\0', start);
    if (end == std::string::npos) end = cmdline.size();
    const std::string arg = cmdline.substr(start, end - start);
    const size_t slash = arg.rfind('/');
    roslaunch |=
        arg.substr(slash == std::string::npos ? 0 : slash + 1) == "roslaunch";
    start = end + 1;
  }
  return roslaunch && kill(parent, SIGINT) == 0;
}

}  // namespace hairl
