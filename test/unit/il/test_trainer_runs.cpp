// Whole runs: resume, thread counts, options found, refusals of bad state.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "../../metrics_rows.h"
#include "hairl/il/label_agreement.h"
#include "hairl/il/trainer.h"
#include "hairl/io/checked_file.h"
#include "hairl/io/checkpoint.h"
#include "trainer_fixtures.h"

namespace hairl {
namespace {

using test::metrics_without_times;

// A run stopped between checkpoints resumes to the same result, shaped f
// (its potential h in the state) or not, with a warm start after the
// checkpoint it resumes from, and with the discriminator's replay (in the
// state, full after the first update; the resumed update is the first to
// draw from it and replace samples in it).
TEST(Trainer, ResumesAKilledRunToTheSameResult) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  struct Variant {
    std::string name;
    bool shaped;
    int warm_start_epochs;  // after 2 iterations: the resumed part's first
    int replay;             // of the 126 steps each update offers
  };
  for (const Variant& variant :
       {Variant{"", false, 0, 0}, Variant{"_shaped", true, 0, 0},
        Variant{"_warm_later", false, 3, 0},
        Variant{"_replay", true, 0, 100}}) {
    const bool shaped = variant.shaped;
    const std::string& name = variant.name;
    SCOPED_TRACE("variant" + name);
    TrainerConfig config = tiny_config("hairl");
    config.discriminator.shaped = shaped;
    config.bc_pretrain_epochs = variant.warm_start_epochs;
    config.bc_pretrain_after = 2;
    config.discriminator_replay = variant.replay;
    const std::string whole = fresh_dir("whole" + name),
                      killed = fresh_dir("killed" + name);
    std::atomic<bool> stop{false};
    {
      Trainer trainer(config, demos, HAIRL_MODEL_DIR, whole);
      run_training(trainer, stop, nullptr);
    }
    {
      // Iterations 1-3, then "killed": the checkpoint is from iteration 2
      // and metrics.csv has a row for iteration 3 that the resume redoes.
      Trainer trainer(config, demos, HAIRL_MODEL_DIR, killed);
      for (int i = 0; i < 3; ++i) {
        trainer.iterate();
        // Draws from LibTorch's global generator beside a run
        // (trainer_node's ~evaluate building a policy) change nothing in it.
        torch::randn({16});
      }
    }
    std::unique_ptr<Trainer> resumed = Trainer::resume(killed, HAIRL_MODEL_DIR);
    EXPECT_EQ(resumed->iteration(), 2);
    EXPECT_EQ(resumed->config().discriminator.shaped, shaped);
    run_training(*resumed, stop, nullptr);
    EXPECT_TRUE(resumed->done());

    std::unique_ptr<Trainer> reference =
        Trainer::resume(whole, HAIRL_MODEL_DIR);
    const auto a = reference->policy()->named_parameters();
    const auto b = resumed->policy()->named_parameters();
    for (const auto& item : a) {
      EXPECT_TRUE(item.value().equal(*b.find(item.key()))) << item.key();
    }
    EXPECT_EQ(metrics_without_times(whole), metrics_without_times(killed));
    // A new run is refused where one exists.
    EXPECT_THROW(Trainer(config, demos, HAIRL_MODEL_DIR, killed),
                 std::invalid_argument);
  }
}

// One seed, one run, whatever the thread count: the environments step in
// fixed slices and LibTorch's kernels at these sizes do not split their
// reductions.
// config/hairl.yaml's settings at a small size: the warm start, the
// accuracy gate, the falling std bound, scaled rewards, and evaluations,
// discriminator updates and checkpoints at periods of their own (5, 3, 10).
TrainerConfig small_shipped_config() {
  TrainerConfig c;
  c.iterations = 40;
  c.demo_steps = 0;
  c.ppo.envs = 2;
  c.ppo.steps = 64;
  c.ppo.epochs = 2;
  // Minibatches small enough that some miss every episode start, so the
  // initial option's logits go without a gradient in them.
  c.ppo.minibatch = 16;
  c.discriminator_epochs = 2;
  c.discriminator_minibatch = 64;
  c.discriminator.hidden = {32};
  c.posterior.hidden = 16;
  c.posterior.layers = 1;
  c.bc_pretrain_epochs = 2;
  c.bc_epochs = 2;
  c.eval_every = 5;
  c.eval_episodes = 1;
  c.checkpoint_every = 10;
  c.threads = ThreadCount{1};
  return c;
}

// Killed just after a checkpoint, at an evaluation, at a discriminator
// update and just before a checkpoint, a run resumed from its state.pt
// equals the uninterrupted one for the 20 or more iterations that follow.
TEST(Trainer, AResumedRunEqualsTheUninterruptedOneWhereverItWasKilled) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  const TrainerConfig config = small_shipped_config();
  const std::string whole = fresh_dir("resume_whole");
  std::atomic<bool> stop{false};
  {
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, whole);
    run_training(trainer, stop, nullptr);
  }
  std::unique_ptr<Trainer> reference = Trainer::resume(whole, HAIRL_MODEL_DIR);
  for (int killed_after : {11, 15, 18, 19}) {
    SCOPED_TRACE("killed after iteration " + std::to_string(killed_after));
    const std::string killed =
        fresh_dir("resume_killed_" + std::to_string(killed_after));
    {
      Trainer trainer(config, demos, HAIRL_MODEL_DIR, killed);
      for (int i = 0; i < killed_after; ++i) trainer.iterate();
    }
    std::unique_ptr<Trainer> resumed = Trainer::resume(killed, HAIRL_MODEL_DIR);
    EXPECT_EQ(resumed->iteration(), 10);
    run_training(*resumed, stop, nullptr);
    EXPECT_EQ(metrics_without_times(whole), metrics_without_times(killed));
    const auto a = reference->policy()->named_parameters();
    const auto b = resumed->policy()->named_parameters();
    for (const auto& item : a) {
      EXPECT_TRUE(item.value().equal(*b.find(item.key()))) << item.key();
    }
  }
}

TEST(Trainer, GivesTheSameRunWithAnyThreadCount) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  TrainerConfig config = tiny_config("hairl");
  config.ppo.envs = 4;
  config.ppo.slice_envs = 1;  // four slices for up to four threads
  std::vector<std::string> runs;
  std::vector<std::vector<torch::Tensor>> weights;
  for (int threads : {1, 2, 4}) {
    config.threads.count = threads;
    runs.push_back(fresh_dir("threads" + std::to_string(threads)));
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, runs.back());
    std::atomic<bool> stop{false};
    run_training(trainer, stop, nullptr);
    weights.push_back(trainer.policy()->parameters());
  }
  for (size_t r = 1; r < runs.size(); ++r) {
    EXPECT_EQ(metrics_without_times(runs[0]), metrics_without_times(runs[r]));
    for (size_t i = 0; i < weights[0].size(); ++i) {
      EXPECT_TRUE(weights[0][i].equal(weights[r][i])) << r << ", " << i;
    }
  }
}

// The patrol task's scripted expert, with its true sub-behaviours.
Demonstrations patrol_demos(int episodes, uint64_t seed,
                            std::vector<int64_t>* truth) {
  const test::TaskFixture f = test::load_task("patrol");
  Env env(f.model, f.task, seed);
  Demonstrations demos;
  demos.task = "patrol";
  demos.observation_size = 1;
  demos.action_size = 1;
  for (int e = 0; e < episodes; ++e) {
    env.reset();
    int option = env.observation()[0] < 0 ? 1 : 0;  // towards the far end
    DemoEpisode episode;
    episode.observations.resize(f.task->horizon(), 1);
    episode.actions.resize(f.task->horizon(), 1);
    episode.rewards.resize(f.task->horizon());
    for (int t = 0; t < f.task->horizon(); ++t) {
      Eigen::VectorXd action(1);
      option =
          patrol_expert_action(env.observation().data(), option, action.data());
      episode.observations.row(t) = env.observation();
      episode.actions.row(t) = action;
      truth->push_back(option);
      episode.rewards[t] = env.step(action).reward;
    }
    demos.episodes.push_back(std::move(episode));
  }
  return demos;
}

// H-AIRL with two options on patrol: a warm start of `bc_epochs`, then two
// iterations; returns the trained policy's Viterbi labels of the demos (their
// own labels removed), step after step.
std::vector<int64_t> patrol_options_found(Demonstrations demos, int bc_epochs,
                                          uint64_t seed,
                                          const std::string& name) {
  TrainerConfig config = tiny_config("hairl");
  config.task = "patrol";
  config.policy.options = 2;
  config.iterations = 2;
  config.ppo.envs = 4;
  config.ppo.steps = 100;
  config.bc_pretrain_epochs = bc_epochs;
  config.seed = seed;
  Trainer trainer(config, demos, HAIRL_MODEL_DIR, fresh_dir(name));
  std::atomic<bool> stop{false};
  run_training(trainer, stop, nullptr);
  for (DemoEpisode& e : demos.episodes) e.options.clear();
  std::vector<int64_t> found;
  for (const auto& episode : trainer.infer_options(demos)) {
    found.insert(found.end(), episode.begin(), episode.end());
  }
  return found;
}

// Annotated demos skip the E-step; the policy learned from them must then
// find the same segments in the demos by itself (Viterbi), or its options
// mean nothing.
TEST(Trainer, LearnsOptionsThatRecoverAnnotatedSubBehaviours) {
  std::vector<int64_t> truth;
  Demonstrations demos = patrol_demos(4, 11, &truth);
  size_t step = 0;
  for (DemoEpisode& e : demos.episodes) {
    for (int t = 0; t < e.length(); ++t) e.options.push_back(truth[step++]);
  }
  const std::vector<int64_t> found =
      patrol_options_found(demos, 40, 0, "patrol");
  // Demo seeds 11-14: 1.000 each.
  EXPECT_GT(label_agreement(found, truth, 2), 0.9);
}

// Unlabelled demos: EM (the behaviour-cloning warm start, labelling first by
// the nearest option mean, then by Viterbi) must find the expert's two
// sub-behaviours, and the trained policy must see them in the demos.
TEST(Trainer, FindsTheSubBehavioursOfUnlabelledDemos) {
  std::vector<int64_t> truth;
  const Demonstrations demos = patrol_demos(4, 11, &truth);
  const std::vector<int64_t> found =
      patrol_options_found(demos, 60, 1, "patrol_em");
  // Demo seeds 11-16 with run seeds 1-6: 1.000 each. Without the
  // nearest-mean rounds EM collapses to one option: 0.50 to 0.53.
  EXPECT_GT(label_agreement(found, truth, 2), 0.9);
}

// demo_labels "check": annotated demos go through the E-step as unlabelled
// ones would, and the trainer scores its labels against theirs.
TEST(Trainer, ChecksTheEStepAgainstTheDemosOwnLabels) {
  std::vector<int64_t> truth;
  Demonstrations demos = patrol_demos(4, 11, &truth);
  size_t step = 0;
  for (DemoEpisode& e : demos.episodes) {
    for (int t = 0; t < e.length(); ++t) e.options.push_back(truth[step++]);
  }
  TrainerConfig config = tiny_config("hairl");
  config.task = "patrol";
  config.policy.options = 2;
  config.iterations = 3;
  config.ppo.envs = 4;
  config.ppo.steps = 100;
  config.bc_pretrain_epochs = 60;
  config.seed = 1;
  config.demo_labels = DemoLabels::kCheck;
  Trainer trainer(config, demos, HAIRL_MODEL_DIR, fresh_dir("patrol_check"));
  double agreement = NAN;
  while (!trainer.done()) {
    const TrainerProgress p = trainer.iterate();
    if (!std::isnan(p.option_agreement)) agreement = p.option_agreement;
  }
  // The labels were not given to it: EM found them (run seeds 1-4 pass), and
  // a figure near 0.5 would mean the E-step did not run or was scored wrongly.
  EXPECT_GT(agreement, 0.9);
  config.demo_labels = DemoLabels::kUse;
  Trainer uses(config, demos, HAIRL_MODEL_DIR, fresh_dir("patrol_use"));
  EXPECT_TRUE(std::isnan(uses.iterate().option_agreement));
}

// A diverged network (a NaN in the critic here, which no action shows) ends
// the run before it reaches the checkpoint: state.pt still holds the last
// good iteration.
TEST(Trainer, StopsADivergedRunBeforeItsCheckpoint) {
  const std::string dir = fresh_dir("diverged");
  Trainer trainer(tiny_config("hairl"), scripted_demos("hopper", 2, 60),
                  HAIRL_MODEL_DIR, dir);
  for (int i = 0; i < 2; ++i) trainer.iterate();  // checkpoint at 2
  const std::string saved = read_all(dir + "/state.pt");
  {
    torch::NoGradGuard no_grad;
    for (auto& item : trainer.policy()->named_parameters()) {
      if (item.key().rfind("critic", 0) == 0) item.value().fill_(NAN);
    }
  }
  try {
    trainer.iterate();
    ADD_FAILURE() << "a non-finite network was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("iteration 3 left the"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_all(dir + "/state.pt"), saved);
  EXPECT_EQ(Trainer::resume(dir, HAIRL_MODEL_DIR)->iteration(), 2);
}

TEST(Trainer, AFinishedRunCanBeExtended) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  TrainerConfig config = tiny_config("hairl");
  config.iterations = 2;
  const std::string run = fresh_dir("extended");
  {
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, run);
    std::atomic<bool> stop{false};
    run_training(trainer, stop, nullptr);
  }
  std::unique_ptr<Trainer> resumed = Trainer::resume(run, HAIRL_MODEL_DIR);
  EXPECT_TRUE(resumed->done());
  EXPECT_THROW(resumed->set_iterations(1), std::invalid_argument);
  resumed->set_iterations(4);
  EXPECT_FALSE(resumed->done());
  std::atomic<bool> stop{false};
  run_training(*resumed, stop, nullptr);
  EXPECT_EQ(resumed->iteration(), 4);
  std::istringstream rows(read_all(run + "/metrics.csv"));
  int lines = 0;
  for (std::string line; std::getline(rows, line);) ++lines;
  EXPECT_EQ(lines, 5);  // the header and 4 iterations
  EXPECT_NE(read_all(run + "/config.yaml").find("iterations: 4"),
            std::string::npos);
  EXPECT_EQ(Trainer::resume(run, HAIRL_MODEL_DIR)->config().iterations, 4);
}

TEST(Trainer, RefusesADamagedState) {
  const std::string dir = fresh_dir("damaged");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/state.pt") << "not a state";
  EXPECT_THROW(Trainer::resume(dir, HAIRL_MODEL_DIR), CheckpointError);
  // A missing folder, or one without a run, says so (not "state.pt does
  // not exist").
  const auto resume_refusal = [](const std::string& folder) {
    try {
      Trainer::resume(folder, HAIRL_MODEL_DIR);
    } catch (const CheckpointError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(
      resume_refusal(fresh_dir("missing")).find("the folder does not exist"),
      std::string::npos);
  const std::string empty = fresh_dir("empty");
  std::filesystem::create_directories(empty);
  EXPECT_NE(
      resume_refusal(empty).find("no run in '" + empty + "': it holds no"),
      std::string::npos);
}

}  // namespace
}  // namespace hairl
