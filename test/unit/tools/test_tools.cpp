// The README's command-line tools run by their bare names once the
// workspace is sourced (catkin's run_tests sources it for every test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "../../command.h"
#include "../test_helpers.h"

namespace hairl {
namespace {

// The README's command lines that start with one of the package's tools:
// backtick spans (which may wrap) and indented lines, after an optional
// "$ " or "time ", whitespace collapsed; a tool's bare name is a mention,
// not a command line.
std::vector<std::string> readme_command_lines(const std::string& readme) {
  const std::regex span(R"(`([^`]+)`|\n    ([^\n]+))");
  const std::regex command(
      R"(^(?:\$ |time )?((?:hairl_[a-z_]+|train_expert|compose_antpush_expert) .*))");
  std::vector<std::string> lines;
  for (auto m = std::sregex_iterator(readme.begin(), readme.end(), span);
       m != std::sregex_iterator(); ++m) {
    const std::string text =
        std::regex_replace((*m)[1].matched ? (*m)[1].str() : (*m)[2].str(),
                           std::regex(R"(\s+)"), " ");
    std::smatch c;
    if (std::regex_match(text, c, command)) lines.push_back(c[1]);
  }
  return lines;
}

// How the test runs each README command line, from the repository's root:
// its placeholders (CONFIG, POLICY.pt, ...) given fixtures, every optional
// [--flag] given (the first of alternatives), outputs in a scratch folder
// ({tmp}); in this order, later lines using what earlier ones made. A
// command the README shows with its output ("$ " and the lines under it)
// must print that output; `figures` (a regex over the README) are figures
// the README gives for the command, which its output must contain.
struct ReadmeCommand {
  const char* as_written;
  const char* run;
  const char* figures = "";
  bool needs_reference = false;  // ../shared/reference beside the repository
};

const ReadmeCommand kReadmeCommands[] = {
    {"hairl_demos info /tmp/hopper.bag [--csv steps.csv]",
     "hairl_demos info data/demos/hopper.bag --csv {tmp}/steps.csv"},
    {"hairl_import INPUT.torch OUTPUT.bag [--task NAME]",
     "hairl_import ../shared/reference/hierairl/Hopper-v2_sample.torch "
     "{tmp}/imported.bag --task hopper",
     "", true},
    {"hairl_import ../shared/reference/hierairl/Hopper-v2_sample.torch "
     "hopper_ref.bag",
     "hairl_import ../shared/reference/hierairl/Hopper-v2_sample.torch "
     "{tmp}/hopper_ref.bag",
     "", true},
    {"hairl_train CONFIG OUTPUT --demos BAG... [--algo A] [--task T] [--seed "
     "N] [--iterations N] [--demo-steps N] [--threads N]",
     "hairl_train test/data/train_tiny.yaml {tmp}/run --demos "
     "data/demos/hopper.bag --algo hairl --task hopper --seed 1 --iterations "
     "2 --demo-steps 1000 --threads 1"},
    {"hairl_train --resume OUTPUT [--iterations N]",
     "hairl_train --resume {tmp}/run --iterations 4"},
    {"hairl_reward info REWARD.pt", "hairl_reward info {tmp}/run/reward.pt"},
    {"hairl_reward eval REWARD.pt BAG... [--policy POLICY.pt]",
     "hairl_reward eval {tmp}/run/reward.pt data/demos/hopper.bag --policy "
     "{tmp}/run/policy.pt"},
    {"hairl_train CONFIG OUTPUT --algo option_ppo --reward REWARD.pt [--task "
     "T] [--seed N] [--iterations N]",
     "hairl_train test/data/train_tiny.yaml {tmp}/ppo --algo option_ppo "
     "--reward {tmp}/run/reward.pt --task hopper --seed 1 --iterations 2"},
    {"hairl_evaluate POLICY.pt [--episodes N] [--seed N] [--sampled | "
     "--sampled-options] [--bag OUT] [--task T]",
     "hairl_evaluate {tmp}/run/policy.pt --episodes 2 --seed 1 --sampled "
     "--bag {tmp}/episodes.bag --task hopper_heavy_torso"},
    {"hairl_render POLICY.pt OUT.mp4 [--episodes N] [--seed N] [--sampled | "
     "--sampled-options] [--size WxH] [--camera track|top|NAME] [--frames "
     "DIR]",
     "hairl_render {tmp}/run/policy.pt {tmp}/policy.mp4 --episodes 1 --seed 1 "
     "--sampled --size 64x48 --camera track --frames {tmp}/frames"},
    {"hairl_render DEMOS.bag OUT.mp4",
     "hairl_render data/demos/hopper.bag {tmp}/demos.mp4"},
    {"train_expert CONFIG OUTPUT [--seed N] [--steps N]",
     "train_expert config/expert_antgoal.yaml {tmp}/skill --seed 1 --steps "
     "4096"},
    {"compose_antpush_expert SKILL.pt OUT.pt",
     "compose_antpush_expert {tmp}/skill/expert.pt {tmp}/antpush.pt"},
    {"hairl_evaluate data/experts/antpush.pt --episodes 100 --seed 7",
     "hairl_evaluate data/experts/antpush.pt --episodes 100 --seed 7",
     R"(\n\| all \| 100 \| ([0-9.]+ %) \| ([0-9.]+ \+- [0-9.]+))"},
    {"hairl_evaluate POLICY.pt --episodes 100 --seed 7",
     "hairl_evaluate {tmp}/run/policy.pt --episodes 100 --seed 7"},
    {"hairl_render data/experts/hopper.pt OUT.mp4 --episodes 3",
     "hairl_render data/experts/hopper.pt {tmp}/hopper.mp4 --episodes 3"},
};

std::string replace_all(std::string text, const std::string& from,
                        const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// The output the README shows under "    $ LINE" (its indented lines up to
// a blank one), "" when it shows none.
std::string shown_output(const std::string& readme, const std::string& line) {
  const size_t at = readme.find("\n    $ " + line + "\n");
  if (at == std::string::npos) return "";
  std::string shown;
  size_t from = readme.find('\n', at + 1) + 1;
  while (readme.compare(from, 4, "    ") == 0) {
    const size_t end = readme.find('\n', from);
    shown += readme.substr(from + 4, end - from - 4) + "\n";
    from = end + 1;
  }
  return shown;
}

// Every command line the README gives a user runs as written and exits 0
// (with the output and figures the README shows for it); the README and
// the table above name the same lines, every tool has one, and each tool
// run bare prints its usage and exits 2 (127 would be a shell that cannot
// find it), and with --help or -h prints it to stdout and exits 0.
TEST(Tools, EveryCommandLineTheReadmeWritesRuns) {
  const std::string repo =
      std::filesystem::canonical(HAIRL_MODEL_DIR).parent_path().string();
  const std::string readme = test::read_text(repo + "/README.md");
  ASSERT_FALSE(readme.empty());
  const std::vector<std::string> written = readme_command_lines(readme);
  std::set<std::string> listed;
  for (const ReadmeCommand& c : kReadmeCommands) listed.insert(c.as_written);
  for (const std::string& line : written) {
    EXPECT_EQ(listed.count(line), 1u)
        << "the README writes `" << line
        << "`: give it a way to run in kReadmeCommands";
  }
  std::set<std::string> tools;
  for (const std::string& line : listed) {
    EXPECT_NE(std::find(written.begin(), written.end(), line), written.end())
        << "the README no longer writes `" << line << "`";
    tools.insert(std::string(line).substr(0, std::string(line).find(' ')));
  }
  EXPECT_EQ(tools, (std::set<std::string>{
                       "hairl_train", "hairl_evaluate", "train_expert",
                       "compose_antpush_expert", "hairl_import", "hairl_demos",
                       "hairl_render", "hairl_reward"}));
  for (const std::string& tool : tools) {  // bare: its usage, exit 2
    const test::CommandResult bare = test::run_command(tool + " 2>&1");
    EXPECT_TRUE(WIFEXITED(bare.status)) << tool << ": " << bare.output;
    EXPECT_EQ(WEXITSTATUS(bare.status), 2) << tool << ": " << bare.output;
    EXPECT_NE(bare.output.find("usage"), std::string::npos) << bare.output;
    // Asked for (stdout alone), the same usage and exit 0.
    for (const char* flag : {" --help", " -h"}) {
      const test::CommandResult help =
          test::run_command(tool + flag + " 2>/dev/null");
      EXPECT_TRUE(WIFEXITED(help.status)) << tool << flag;
      EXPECT_EQ(WEXITSTATUS(help.status), 0) << tool << flag;
      EXPECT_EQ(help.output, bare.output) << tool << flag;
    }
  }

  const std::string tmp = testing::TempDir() + "/readme_commands";
  test::run_command("rm -rf " + tmp + " && mkdir -p " + tmp);
  const bool reference = std::filesystem::exists(
      repo + "/../shared/reference/hierairl/Hopper-v2_sample.torch");
  for (const ReadmeCommand& c : kReadmeCommands) {
    SCOPED_TRACE(c.as_written);
    if (c.needs_reference && !reference) {
      std::printf("skipping `%s`: ../shared/reference is absent\n",
                  c.as_written);
      continue;
    }
    const std::string run = replace_all(c.run, "{tmp}", tmp);
    const test::CommandResult r =
        test::run_command("cd " + repo + " && " + run + " 2>&1");
    ASSERT_EQ(r.status, 0) << run << "\n" << r.output;
    const std::string shown = shown_output(readme, c.as_written);
    if (!shown.empty()) {
      EXPECT_EQ(replace_all(r.output, tmp + "/", ""), shown) << run;
    }
    std::smatch figures;
    if (*c.figures != '\0') {
      ASSERT_TRUE(std::regex_search(readme, figures, std::regex(c.figures)))
          << "the README no longer gives " << c.figures;
      for (size_t i = 1; i < figures.size(); ++i) {
        EXPECT_NE(r.output.find(figures[i]), std::string::npos)
            << "the README says " << figures[i] << ", `" << run << "` prints:\n"
            << r.output;
      }
    }
  }
}

// TrainProgress.msg is generated from the record's one definition
// (il/progress.h); an edit of either alone fails here.
// The benchmark tools (rosrun only; bare, some of them run a benchmark)
// print their usage for --help or -h, exit 0, and refuse a flag without
// its value with the same usage on stderr and exit 2.
TEST(Tools, TheBenchToolsShowTheirUsage) {
  for (const char* tool :
       {"hairl_bench", "hairl_bench_demos", "hairl_bench_options",
        "hairl_bench_policy", "hairl_bench_workers"}) {
    const std::string run = std::string("rosrun hairl ") + tool;
    const test::CommandResult help = test::run_command(run + " --help");
    EXPECT_TRUE(WIFEXITED(help.status)) << tool;
    EXPECT_EQ(WEXITSTATUS(help.status), 0) << tool << ": " << help.output;
    EXPECT_EQ(help.output.rfind(std::string("usage: ") + tool + " ", 0), 0u)
        << help.output;
    const test::CommandResult short_flag = test::run_command(run + " -h");
    EXPECT_EQ(short_flag.output, help.output) << tool;
  }
  // A trailing flag without its value: refused, not dropped.
  for (const char* line :
       {"hairl_bench models --steps", "hairl_bench_demos --steps",
        "hairl_bench_options config.yaml out --seed",
        "hairl_bench_policy --calls"}) {
    const test::CommandResult r = test::run_command(
        std::string("rosrun hairl ") + line + " 2>&1 >/dev/null");
    EXPECT_TRUE(WIFEXITED(r.status)) << line;
    EXPECT_EQ(WEXITSTATUS(r.status), 2) << line << ": " << r.output;
    EXPECT_NE(r.output.find("usage: "), std::string::npos) << line;
  }
}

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

}  // namespace
}  // namespace hairl
