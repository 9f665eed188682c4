// The README's command-line tools run by their bare names once the
// workspace is sourced (catkin's run_tests sources it for every test).
#include <gtest/gtest.h>

#include <string>

#include "../command.h"

namespace hairl {
namespace {

TEST(Tools, EveryCommandTheReadmeNamesIsOnPath) {
  for (const char* tool :
       {"hairl_train", "hairl_evaluate", "train_expert",
        "compose_antpush_expert", "hairl_import", "hairl_demos"}) {
    SCOPED_TRACE(tool);
    // Without arguments each prints its usage and exits with 2; a shell
    // that cannot find it exits with 127.
    const test::CommandResult run =
        test::run_command(std::string(tool) + " 2>&1");
    EXPECT_TRUE(WIFEXITED(run.status)) << run.output;
    EXPECT_EQ(WEXITSTATUS(run.status), 2) << run.output;
    EXPECT_NE(run.output.find("usage"), std::string::npos) << run.output;
  }
}

}  // namespace
}  // namespace hairl
