// The README's command-line tools run by their bare names once the
// workspace is sourced (catkin's run_tests sources it for every test).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "../../command.h"
#include "hairl/ros/launch_end.h"

namespace hairl {
namespace {

// Every command line of the README that starts with one of the package's
// tools (in backticks or an indented block): the tool runs by its bare name
// (without arguments it prints its usage and exits with 2; a shell that
// cannot find it exits with 127), and every flag the README gives it is one
// its usage names.
TEST(Tools, EveryCommandTheReadmeWritesRunsAsWritten) {
  std::ifstream in(std::filesystem::canonical(HAIRL_MODEL_DIR).parent_path() /
                   "README.md");
  ASSERT_TRUE(in.good());
  const std::string readme{std::istreambuf_iterator<char>(in),
                           std::istreambuf_iterator<char>()};
  const std::regex command(
      R"((?:`|\n    \$? ?)((?:hairl_[a-z_]+|train_expert|compose_antpush_expert)(?=[ `\n])[^`\n]*))");
  const std::regex flag(R"(--[a-z][a-z-]*)");
  std::map<std::string, std::set<std::string>> flags;  // by tool
  for (auto m = std::sregex_iterator(readme.begin(), readme.end(), command);
       m != std::sregex_iterator(); ++m) {
    const std::string line = (*m)[1];
    const std::string tool = line.substr(0, line.find(' '));
    std::set<std::string>& used = flags[tool];
    for (auto f = std::sregex_iterator(line.begin(), line.end(), flag);
         f != std::sregex_iterator(); ++f) {
      used.insert(f->str());
    }
  }
  // The tools a user is shown: a README that stopped naming one fails here.
  for (const char* tool : {"hairl_train", "hairl_evaluate", "train_expert",
                           "compose_antpush_expert", "hairl_import",
                           "hairl_demos", "hairl_render"}) {
    EXPECT_EQ(flags.count(tool), 1u) << tool;
  }
  for (const auto& [tool, used] : flags) {
    SCOPED_TRACE(tool);
    const test::CommandResult run = test::run_command(tool + " 2>&1");
    EXPECT_TRUE(WIFEXITED(run.status)) << run.output;
    EXPECT_EQ(WEXITSTATUS(run.status), 2) << run.output;
    EXPECT_NE(run.output.find("usage"), std::string::npos) << run.output;
    for (const std::string& f : used) {
      EXPECT_NE(run.output.find(f), std::string::npos)
          << "the README gives " << tool << " " << f
          << ", which its usage does not name:\n"
          << run.output;
    }
  }
}

// TrainProgress.msg is generated from the record's one definition
// (il/progress.h); an edit of either alone fails here.
TEST(Tools, TrainProgressMsgIsTheRecordsDefinition) {
  const test::CommandResult check =
      test::run_command("python3 " HAIRL_MODEL_DIR
                        "/../scripts/train_progress_msg.py --check 2>&1");
  EXPECT_EQ(check.status, 0) << check.output;
}

// bench/same_results.sh's short form: every algo for 10 iterations (each
// phase runs: E-step, discriminator, posterior, PPO, evaluation,
// checkpoint) and 5 iterations of expert training give the metrics rows and
// checkpoints recorded in test/data/same_results_short, bit for bit. A
// change meant to change results records them anew (the script's record
// mode, with these settings) and says why in its commit.
TEST(Tools, EveryAlgoGivesItsRecordedResults) {
  // The repository itself, not the workspace's view of it (whose scripts
  // would look for the workspace inside it).
  const std::string repo =
      std::filesystem::canonical(HAIRL_MODEL_DIR).parent_path().string();
  const test::CommandResult compare =
      test::run_command("ITERATIONS=10 EXPERT_STEPS=20480 bash " + repo +
                        "/bench/same_results.sh compare " + repo +
                        "/test/data/same_results_short 2>&1");
  EXPECT_EQ(compare.status, 0) << compare.output;
}

// A recorded bag films from its joint_states; one without the robot's free
// joint, or a setting that cannot render, is refused by name, leaving no
// video behind.
TEST(Tools, HairlRenderFilmsABagAndRefusesWhatItCannot) {
  const std::string dir = HAIRL_MODEL_DIR "/../data/demos/";
  const std::string mp4 = testing::TempDir() + "/bag_film.mp4";
  std::remove(mp4.c_str());
  const test::CommandResult film = test::run_command(
      "hairl_render " + dir + "hopper.bag " + mp4 + " --size 64x48 2>&1");
  ASSERT_EQ(film.status, 0) << film.output;
  // Hopper's 125 steps a second, at most 50 frames a second: every third
  // pose of the 1,000-step episode and its last state.
  EXPECT_EQ(test::run_command("ffprobe -v error -count_frames -show_entries "
                              "stream=nb_read_frames -of csv=p=0 " +
                              mp4)
                .output,
            "334\n");
  std::remove(mp4.c_str());

  const test::CommandResult bad_size = test::run_command(
      "hairl_render " + dir + "hopper.bag " + mp4 + " --size 0x48 2>&1");
  EXPECT_EQ(WEXITSTATUS(bad_size.status), 1) << bad_size.output;
  EXPECT_NE(bad_size.output.find("--size"), std::string::npos)
      << bad_size.output;
  const test::CommandResult bad_camera = test::run_command(
      "hairl_render " + dir + "hopper.bag " + mp4 + " --camera nowhere 2>&1");
  EXPECT_EQ(WEXITSTATUS(bad_camera.status), 1) << bad_camera.output;
  EXPECT_NE(bad_camera.output.find("camera 'nowhere'"), std::string::npos)
      << bad_camera.output;
  const test::CommandResult no_bag =
      test::run_command("hairl_render /nonexistent.bag " + mp4 + " 2>&1");
  EXPECT_EQ(WEXITSTATUS(no_bag.status), 1) << no_bag.output;
  EXPECT_NE(no_bag.output.find("/nonexistent.bag"), std::string::npos)
      << no_bag.output;
  for (const std::string& left : {mp4, mp4 + ".partial"}) {
    EXPECT_FALSE(std::ifstream(left).good()) << left << " was left behind";
  }
}

// roslaunch LAUNCH ARGS on a master of its own (a free port) with its logs
// in a scratch ROS_HOME, stopped after two minutes; its output and status.
test::CommandResult launch(const std::string& launch, const std::string& args,
                           const std::string& name) {
  const std::string home = testing::TempDir() + "/launch_" + name;
  return test::run_command(
      "port=$(python3 -c 'import socket; s=socket.socket(); "
      "s.bind((\"127.0.0.1\", 0)); print(s.getsockname()[1])'); "
      "rm -rf " +
      home + "; mkdir -p " + home + "; ROS_HOME=" + home +
      " timeout 120 roslaunch -p $port hairl " + launch + " " + args + " 2>&1");
}

// A run that ends as asked ends its launch without roslaunch's red
// "REQUIRED process has died"; the launch exits 0 (not 124: it ended
// before the timeout).
TEST(Launch, ATrainingRunThatEndsAsAskedEndsTheLaunchCleanly) {
  const std::string run = testing::TempDir() + "/launch_train_run";
  test::run_command("rm -rf " + run);
  const test::CommandResult r =
      launch("train.launch",
             "config:=$(rospack find hairl)/test/data/train_tiny.yaml "
             "eval_episodes:=1 output:=" +
                 run,
             "train");
  ASSERT_TRUE(WIFEXITED(r.status)) << r.output;
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
  EXPECT_EQ(r.output.find("REQUIRED process"), std::string::npos) << r.output;
  EXPECT_TRUE(std::ifstream(run + "/result.yaml").good()) << r.output;
}

// A failed run says why and still ends the launch (roslaunch, stopping it,
// does not show its exit status 1).
TEST(Launch, AFailedRunEndsTheLaunchAndSaysWhy) {
  const test::CommandResult r =
      launch("train.launch",
             "config:=$(rospack find hairl)/test/data/train_tiny.yaml "
             "demos:=/nonexistent/demos.bag output:=" +
                 testing::TempDir() + "/launch_failed_run",
             "failed");
  ASSERT_TRUE(WIFEXITED(r.status)) << r.output;
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;  // not the timeout's 124
  EXPECT_NE(r.output.find("/nonexistent/demos.bag"), std::string::npos)
      << r.output;
}

TEST(Launch, ARecordingThatEndsAsAskedEndsTheLaunchCleanly) {
  const std::string bag = testing::TempDir() + "/launch_record.bag";
  std::remove(bag.c_str());
  const test::CommandResult r = launch(
      "record.launch", "episodes:=1 use_sim_time:=false bag:=" + bag, "record");
  ASSERT_TRUE(WIFEXITED(r.status)) << r.output;
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
  EXPECT_EQ(r.output.find("REQUIRED process"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 whole episode(s)"), std::string::npos) << r.output;
  EXPECT_TRUE(std::ifstream(bag).good()) << r.output;
}

// Outside roslaunch (this test's parent is a shell or catkin), nothing is
// signalled.
TEST(Launch, EndLaunchDoesNothingWithoutARoslaunchParent) {
  EXPECT_FALSE(end_launch());
}

}  // namespace
}  // namespace hairl
