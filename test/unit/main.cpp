// gtest main for the library tests, with a time limit: a test binary that
// hangs is killed with the name of the test it was running.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>

namespace {
void on_time_limit(int) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const char* name = test ? test->name() : "(between tests)";
  const char prefix[] = "\ntime limit reached while running ";
  write(STDERR_FILENO, prefix, sizeof(prefix) - 1);
  write(STDERR_FILENO, name, std::strlen(name));
  write(STDERR_FILENO, "\n", 1);
  _exit(1);
}
}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // HAIRL_TEST_TIME_LIMIT (seconds) overrides the default of 300.
  const char* limit = std::getenv("HAIRL_TEST_TIME_LIMIT");
  std::signal(SIGALRM, on_time_limit);
  alarm(limit ? std::atoi(limit) : 300);
  return RUN_ALL_TESTS();
}
