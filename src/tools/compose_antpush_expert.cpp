// compose_antpush_expert: AntPush's composed expert from a trained AntGoal
// skill (nn/antpush_expert.h).
//
//   compose_antpush_expert SKILL.pt OUTPUT.pt
//
// SKILL.pt is a flat policy checkpoint of task antgoal (train_expert with
// config/expert_antgoal.yaml); OUTPUT.pt is a policy checkpoint of task
// antpush that every policy tool and node loads.
#include <cstdio>

#include "arguments.h"
#include "hairl/io/checkpoint.h"
#include "hairl/nn/antpush_expert.h"

namespace {
constexpr char kUsage[] = "usage: compose_antpush_expert SKILL.pt OUTPUT.pt\n";
int usage() { return hairl::refuse_with_usage(kUsage); }
}  // namespace

int main(int argc, char** argv) {
  if (hairl::asks_for_help(argc, argv)) return hairl::show_usage(kUsage);
  if (argc != 3) return usage();
  try {
    hairl::PolicyCheckpoint skill = hairl::load_policy(argv[1]);
    if (skill.task != "antgoal") {
      throw std::invalid_argument(std::string(argv[1]) + " is a policy for " +
                                  skill.task + "; expected one for antgoal");
    }
    const hairl::Policy expert = hairl::make_policy(
        107, 8, hairl::antpush_expert_config(skill.policy->config()));
    dynamic_cast<hairl::AntPushExpertImpl&>(*expert).set_skill(*skill.policy);
    hairl::save_policy(argv[2], "antpush", *expert, skill.training_steps);
    std::printf("compose_antpush_expert: %s (skill of %llu steps) -> %s\n",
                argv[1], static_cast<unsigned long long>(skill.training_steps),
                argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compose_antpush_expert: %s\n", e.what());
    return 1;
  }
  return 0;
}
