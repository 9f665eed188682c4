// The imitation-learning pieces: E-step, log-space discriminator, posterior,
// and the trainer's configuration and resume.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "hairl/il/estep.h"
#include "hairl/il/label_agreement.h"
#include "hairl/il/trainer.h"
#include "hairl/io/checked_file.h"
#include "hairl/io/checkpoint.h"
#include "hairl/nn/discriminator.h"
#include "hairl/nn/posterior.h"
#include "hairl/rl/segments.h"
#include "test_helpers.h"

namespace hairl {
namespace {

double path_score(const torch::Tensor& high, const torch::Tensor& low,
                  const std::vector<int64_t>& path) {
  const int64_t n = low.size(1);
  double score =
      high[0][n][path[0]].item<double>() + low[0][path[0]].item<double>();
  for (size_t t = 1; t < path.size(); ++t) {
    score += high[t][path[t - 1]][path[t]].item<double>() +
             low[t][path[t]].item<double>();
  }
  return score;
}

// One record: each CSV column has its value, the PPO ones from PpoStats.
TEST(Progress, RowsFollowTheColumns) {
  TrainerProgress p;
  p.iteration = 7;
  p.ppo.entropy_low = -3.5;
  p.option_agreement = 0.25;
  const std::vector<std::string> columns = progress_columns();
  const std::vector<double> row = progress_row(p);
  ASSERT_EQ(row.size(), columns.size());
  EXPECT_EQ(columns.front(), "iteration");
  EXPECT_EQ(row.front(), 7.0);
  EXPECT_EQ(columns.back(), "option_agreement");
  EXPECT_EQ(row.back(), 0.25);
  const auto entropy_low =
      std::find(columns.begin(), columns.end(), "entropy_low");
  ASSERT_NE(entropy_low, columns.end());
  EXPECT_EQ(row[entropy_low - columns.begin()], -3.5);
  // The budget and the best return are the message's, not the CSV's.
  EXPECT_EQ(std::count(columns.begin(), columns.end(), "iterations"), 0);
  EXPECT_EQ(progress_line(p).rfind("iter    7/0", 0), 0u) << progress_line(p);
}

TEST(Viterbi, FindsTheBestPathOfABruteForceEnumeration) {
  torch::manual_seed(3);
  for (int trial = 0; trial < 5; ++trial) {
    const int64_t length = 6, n = 3;
    const torch::Tensor high =
        torch::log_softmax(torch::randn({length, n + 1, n}) * 2, -1)
            .to(torch::kDouble);
    const torch::Tensor low = torch::randn({length, n}, torch::kDouble) * 3;
    double best = -INFINITY;
    std::vector<int64_t> path(length);
    for (int64_t code = 0; code < 729; ++code) {  // 3^6 paths
      int64_t c = code;
      for (int64_t t = 0; t < length; ++t, c /= n) path[t] = c % n;
      best = std::max(best, path_score(high, low, path));
    }
    const std::vector<int64_t> found = viterbi_path(high, low);
    ASSERT_EQ(found.size(), static_cast<size_t>(length));
    EXPECT_NEAR(path_score(high, low, found), best, 1e-9) << "trial " << trial;
  }
}

TEST(Viterbi, LabelAgreementTakesTheBestRenaming) {
  EXPECT_DOUBLE_EQ(label_agreement({1, 1, 0, 0}, {0, 0, 1, 1}, 2), 1.0);
  EXPECT_DOUBLE_EQ(label_agreement({1, 1, 1, 0}, {0, 0, 1, 1}, 2), 0.75);
  EXPECT_THROW(label_agreement({0, 1}, {0}, 2), std::invalid_argument);
  EXPECT_THROW(label_agreement({0, 2}, {0, 1}, 2), std::invalid_argument);
}

TEST(Viterbi, ManyToOneAgreementLetsOptionsShareALabel) {
  // Options 0 and 2 both stand for label 1; option 1 for label 0.
  EXPECT_DOUBLE_EQ(many_to_one_agreement({0, 2, 1, 1}, {1, 1, 0, 0}, 3), 1.0);
  EXPECT_DOUBLE_EQ(label_agreement({0, 2, 1, 1}, {1, 1, 0, 0}, 3), 0.75);
  // More true labels than options: option 0 takes its most frequent one.
  EXPECT_DOUBLE_EQ(many_to_one_agreement({0, 0, 0, 1}, {2, 2, 3, 0}, 2), 0.75);
  EXPECT_THROW(many_to_one_agreement({0, 1}, {0}, 2), std::invalid_argument);
  EXPECT_THROW(many_to_one_agreement({0, 2}, {0, 1}, 2), std::invalid_argument);
  EXPECT_THROW(many_to_one_agreement({0, 1}, {0, -1}, 2),
               std::invalid_argument);
}

TEST(Segments, SplitARolloutAtEpisodeStarts) {
  // 2 environments x 4 steps, time-major; option count 2 (dummy 2).
  // env 0 starts a new episode at t = 2; env 1 runs through.
  const torch::Tensor prev = torch::tensor({2, 1, 0, 1, 2, 0, 1, 1});
  const Segments s = rollout_segments(prev, 4, 2, 2);
  ASSERT_EQ(s.count(), 3);
  EXPECT_EQ(s.rows(), 8);
  EXPECT_EQ(s.row(0, 1), 2);  // env 0, t = 1
  EXPECT_EQ(s.lengths[0], 2);
  EXPECT_EQ(s.starts[1], 4);  // env 0's second episode starts at t = 2
  EXPECT_EQ(s.lengths[2], 4);
  const torch::Tensor options = torch::tensor({0, 1, 1, 1, 1, 1, 0, 0});
  const torch::Tensor p = previous_options(options, s, 2);
  EXPECT_TRUE(p.equal(torch::tensor({2, 2, 0, 1, 2, 1, 1, 1})));
}

TEST(Discriminator, LogSpaceDMatchesTheDirectFormulaAndStaysFinite) {
  const torch::Tensor f = torch::tensor({-3.0, 0.0, 1.5, 4.0}, torch::kDouble);
  const torch::Tensor log_pi =
      torch::tensor({2.0, -1.0, 0.5, -6.0}, torch::kDouble);
  const torch::Tensor direct = f.exp() / (f.exp() + log_pi.exp());
  const torch::Tensor logit = f - log_pi;
  EXPECT_TRUE(torch::allclose(log_d(logit).exp(), direct, 1e-12, 1e-12));
  EXPECT_TRUE(
      torch::allclose(log_one_minus_d(logit).exp(), 1 - direct, 1e-12, 1e-12));
  // The reward log D - log(1 - D) is the logit itself.
  EXPECT_TRUE(torch::allclose(log_d(logit) - log_one_minus_d(logit), logit,
                              1e-9, 1e-9));
  // A density of e^100 (sigma near e^-20 in a few dimensions) or e^-100:
  // in float the direct formula gives inf/inf or 0/0; log space does not.
  const torch::Tensor big_f = torch::tensor({100.0f, -100.0f, 100.0f});
  const torch::Tensor big_log_pi = torch::tensor({100.0f, 100.0f, -100.0f});
  const torch::Tensor naive = big_f.exp() / (big_f.exp() + big_log_pi.exp());
  EXPECT_TRUE(naive.isnan().any().item<bool>());
  const torch::Tensor stable = log_d(big_f - big_log_pi);
  EXPECT_TRUE(stable.isfinite().all().item<bool>());
  EXPECT_NEAR(stable[0].item<double>(), std::log(0.5), 1e-6);
  EXPECT_NEAR(stable[1].item<double>(), -200.0, 1e-3);
  EXPECT_TRUE(
      log_one_minus_d(big_f - big_log_pi).isfinite().all().item<bool>());
}

TEST(Discriminator, HasOneOutputPerOptionPair) {
  torch::manual_seed(0);
  Discriminator d(3, 2, 4, DiscriminatorConfig());
  const torch::Tensor obs = torch::randn({1, 3}).expand({2, 3});
  const torch::Tensor act = torch::randn({1, 2}).expand({2, 2});
  const torch::Tensor f =
      d->forward(obs, torch::tensor({4, 0}), torch::tensor({1, 1}), act);
  EXPECT_NE(f[0].item<double>(), f[1].item<double>());  // pair (4,1) vs (0,1)
  Discriminator flat(3, 2, 0, DiscriminatorConfig());
  EXPECT_EQ(
      flat->forward(obs, torch::tensor({4, 0}), torch::tensor({1, 1}), act)
          .sizes(),
      torch::IntArrayRef({2}));
}

// The best-threshold accuracy against a sweep over every threshold, with
// ties (scores from a few values), and its special cases.
TEST(Discriminator, BestThresholdAccuracyMatchesASweepOverThresholds) {
  torch::manual_seed(3);
  for (int trial = 0; trial < 20; ++trial) {
    const torch::Tensor expert =
        torch::randint(0, 8, {30}, torch::kDouble) + trial % 3;
    const torch::Tensor policy = torch::randint(0, 8, {50}, torch::kDouble);
    double best = 0.5;  // a threshold below every score
    for (const torch::Tensor& t : {expert, policy}) {
      for (int64_t i = 0; i < t.numel(); ++i) {
        const double cut = t[i].item<double>();
        best = std::max(
            best, ((expert > cut).to(torch::kDouble).mean().item<double>() +
                   (policy <= cut).to(torch::kDouble).mean().item<double>()) /
                      2);
      }
    }
    EXPECT_NEAR(best_threshold_accuracy(expert, policy), best, 1e-12);
  }
  const torch::Tensor low = torch::tensor({1.0, 2.0});
  const torch::Tensor high = torch::tensor({3.0, 4.0});
  EXPECT_DOUBLE_EQ(best_threshold_accuracy(high, low), 1.0);
  EXPECT_DOUBLE_EQ(best_threshold_accuracy(high + 100, low + 100), 1.0);
  EXPECT_DOUBLE_EQ(best_threshold_accuracy(low, high), 0.5);  // one direction
  EXPECT_DOUBLE_EQ(best_threshold_accuracy(low, low), 0.5);   // ties: no cut
}

// Sequences whose hidden option switches rarely and shows, noisily, in the
// observation: a posterior that learns them must recover the options.
struct Synthetic {
  torch::Tensor observations, options;
  Segments segments;
};
Synthetic synthetic_sequences(int count, int length,
                              const torch::Tensor& means) {
  const int64_t options = means.size(0);
  Synthetic s;
  s.observations = torch::empty({count * length, 3});
  s.options = torch::empty({count * length}, torch::kLong);
  for (int i = 0; i < count; ++i) {
    s.segments.starts.push_back(i * length);
    s.segments.lengths.push_back(length);
    int64_t z = torch::randint(options, {1}).item<int64_t>();
    for (int t = 0; t < length; ++t) {
      if (torch::rand({1}).item<double>() < 0.05) {
        z = torch::randint(options, {1}).item<int64_t>();
      }
      s.options[i * length + t] = z;
      s.observations[i * length + t] = means[z] + 0.7 * torch::randn({3});
    }
  }
  return s;
}

TEST(Posterior, RecoversKnownOptionsOnSyntheticSequences) {
  torch::set_num_threads(1);
  torch::manual_seed(5);
  const int n = 3;
  const torch::Tensor means = torch::randn({n, 3}) * 1.5;
  const Synthetic train = synthetic_sequences(32, 60, means);
  const Synthetic test = synthetic_sequences(16, 60, means);
  Posterior posterior(3, n, PosteriorConfig());
  torch::optim::Adam adam(posterior->parameters(),
                          torch::optim::AdamOptions(1e-2));
  const torch::Tensor prev = previous_options(train.options, train.segments, n);
  for (int epoch = 0; epoch < 40; ++epoch) {
    const torch::Tensor loss = torch::nll_loss(
        posterior->log_probs(train.observations, prev, train.segments),
        train.options);
    adam.zero_grad();
    loss.backward();
    adam.step();
  }
  // On unseen sequences, teacher-forced argmax and free-running samples.
  const torch::Tensor test_prev =
      previous_options(test.options, test.segments, n);
  torch::NoGradGuard no_grad;
  const torch::Tensor guess =
      posterior->log_probs(test.observations, test_prev, test.segments)
          .argmax(-1);
  const double forced =
      guess.eq(test.options).to(torch::kDouble).mean().item<double>();
  EXPECT_GT(forced, 0.95);  // seeds 1-6: 0.974 to 0.994
  const torch::Tensor sampled =
      posterior->sample(test.observations, test.segments);
  const double free_running =
      sampled.eq(test.options).to(torch::kDouble).mean().item<double>();
  EXPECT_GT(free_running, 0.8);  // seeds 1-6: 0.855 to 0.986
}

// Demos from a fixed open-loop gait: enough for the trainer's mechanics.
Demonstrations scripted_demos(const std::string& task_name, int episodes,
                              int length) {
  const test::TaskFixture f = test::load_task(task_name);
  Env env(f.model, f.task, 7);
  Demonstrations demos;
  demos.task = task_name;
  demos.observation_size = env.observation_size();
  demos.action_size = env.action_size();
  for (int e = 0; e < episodes; ++e) {
    DemoEpisode episode;
    std::vector<Eigen::VectorXd> obs, act;
    std::vector<double> rewards;
    env.reset();
    for (int t = 0; t < length; ++t) {
      Eigen::VectorXd a(env.action_size());
      for (int i = 0; i < a.size(); ++i) a[i] = 0.5 * std::sin(0.3 * t + i);
      obs.push_back(env.observation());
      act.push_back(a);
      const EnvStep step = env.step(a);
      rewards.push_back(step.reward);
      if (step.done()) break;
    }
    episode.observations.resize(obs.size(), demos.observation_size);
    episode.actions.resize(obs.size(), demos.action_size);
    episode.rewards.resize(obs.size());
    for (size_t t = 0; t < obs.size(); ++t) {
      episode.observations.row(t) = obs[t];
      episode.actions.row(t) = act[t];
      episode.rewards[t] = rewards[t];
    }
    episode.source = "scripted#" + std::to_string(e);
    demos.episodes.push_back(std::move(episode));
  }
  return demos;
}

TrainerConfig tiny_config(const std::string& algo) {
  TrainerConfig c;
  c.algo = algo;
  // The paper's settings, which the learning tests' margins were measured
  // at: no warm start, no accuracy gate, a fixed std bound of 1, lr 3e-4,
  // tau 1.
  c.airl_temperature = 1.0;
  c.bc_pretrain_epochs = 0;
  c.discriminator_max_accuracy = 1.0;
  c.log_std_max_drop = 0.0;
  c.policy.log_std_init = 0.0;
  c.policy.log_std_max = 0.0;
  c.ppo.lr_high = c.ppo.lr_low = c.ppo.lr_critic = 3e-4;
  c.iterations = 4;
  c.demo_steps = 0;
  c.ppo.envs = 2;
  c.ppo.steps = 64;
  c.ppo.epochs = 2;
  c.ppo.minibatch = 64;
  c.discriminator_every = 2;
  c.discriminator_epochs = 2;
  c.discriminator_minibatch = 64;
  c.discriminator.hidden = {32};
  c.posterior.hidden = 16;
  c.posterior_epochs = 2;
  c.bc_epochs = 2;
  c.eval_every = 2;
  c.eval_episodes = 1;
  c.checkpoint_every = 2;
  return c;
}

std::string fresh_dir(const std::string& name) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("hairl_test_" + name))
          .string();
  std::filesystem::remove_all(dir);
  return dir;
}

// A demo matrix as a float tensor (a copy).
torch::Tensor demo_tensor(const DemoMatrix& m) {
  return torch::from_blob(const_cast<double*>(m.data()), {m.rows(), m.cols()},
                          torch::kDouble)
      .to(torch::kFloat);
}

// What validate() refuses the config with; empty when it accepts it (so
// every find below fails then).
std::string refusal(const TrainerConfig& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(TrainerConfig, RefusesBadValuesNamingThem) {
  TrainerConfig c;
  c.algo = "hairll";
  EXPECT_NE(refusal(c).find("hairll"), std::string::npos);
  EXPECT_NE(refusal(c).find("option_gail"), std::string::npos);
  c = TrainerConfig();
  c.e_step = "guess";
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = TrainerConfig();
  c.demo_labels = "ignore";
  EXPECT_NE(refusal(c).find("demo_labels is 'ignore'"), std::string::npos);
  c = TrainerConfig();
  for (const char* form : {"d", "logit", "softplus"}) {
    c.airl_reward = form;
    EXPECT_NO_THROW(c.validate()) << form;
  }
  c.airl_reward = "exp";
  EXPECT_NE(refusal(c).find("softplus"), std::string::npos);
  c = TrainerConfig();
  c.airl_option_temperature = -1;
  EXPECT_NE(refusal(c).find("airl_option_temperature"), std::string::npos);
  c = TrainerConfig();
  c.airl_log_pi = "clipped";
  EXPECT_NE(refusal(c).find("airl_log_pi is 'clipped'"), std::string::npos);
  c = TrainerConfig();
  c.argmax_option_envs = c.ppo.envs;  // the high level would learn nothing
  EXPECT_NE(refusal(c).find("argmax_option_envs is 8"), std::string::npos);
  c = TrainerConfig();
  c.discriminator_gate = "g";
  EXPECT_NE(refusal(c).find("discriminator_gate is 'g'"), std::string::npos);
  c = TrainerConfig();
  c.algo = "hbc";  // BC has no rollouts to train the posterior on
  c.e_step = "posterior";
  EXPECT_NE(refusal(c).find("use e_step 'viterbi'"), std::string::npos);
  c = TrainerConfig();
  c.final_episodes = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  EXPECT_THROW(read_trainer_config(Config::from_string("itrations: 3")),
               std::invalid_argument);
  // threads: auto or a positive count, the message naming what came.
  EXPECT_TRUE(read_trainer_config(Config::from_string("threads: auto"))
                  .threads.is_auto());
  EXPECT_EQ(
      read_trainer_config(Config::from_string("threads: 3")).threads.count, 3);
  for (const char* bad : {"threads: 0", "threads: many", "threads: 2.5"}) {
    try {
      read_trainer_config(Config::from_string(bad));
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("expected auto or a positive"),
                std::string::npos)
          << e.what();
    }
  }
  // The YAML written into checkpoints reads back to the same config.
  TrainerConfig custom = tiny_config("hgail");
  custom.threads.count = 3;
  const TrainerConfig again =
      read_trainer_config(Config::from_string(trainer_config_to_yaml(custom)));
  EXPECT_EQ(trainer_config_to_yaml(again), trainer_config_to_yaml(custom));
}

// One set of defaults: a TrainerConfig{} (what library users and the tests
// start from) is the configuration the package ships.
TEST(TrainerConfig, DefaultsAreTheShippedConfig) {
  const std::string shipped = HAIRL_MODEL_DIR "/../config/hairl.yaml";
  EXPECT_EQ(
      trainer_config_to_yaml(TrainerConfig()),
      trainer_config_to_yaml(read_trainer_config(Config::from_file(shipped))));
}

// A section named after a task overrides the settings for that task only,
// whether the task comes from the file or from the caller.
TEST(TrainerConfig, ATaskSectionOverridesForThatTaskOnly) {
  const Config file = Config::from_string(
      "task: hopper\nbc_lr: 0.01\nppo:\n  epochs: 4\n"
      "walker2d:\n  bc_lr: 0.02\n  ppo:\n    epochs: 6\n");
  const TrainerConfig hopper = read_trainer_config(file);
  EXPECT_EQ(hopper.task, "hopper");
  EXPECT_DOUBLE_EQ(hopper.bc_lr, 0.01);
  EXPECT_EQ(hopper.ppo.epochs, 4);
  const TrainerConfig walker = read_trainer_config(file, "walker2d");
  EXPECT_EQ(walker.task, "walker2d");
  EXPECT_DOUBLE_EQ(walker.bc_lr, 0.02);
  EXPECT_EQ(walker.ppo.epochs, 6);
  EXPECT_EQ(walker.bc_minibatch, hopper.bc_minibatch);
  EXPECT_DOUBLE_EQ(
      read_trainer_config(Config::from_string("task: walker2d\n"
                                              "walker2d: {bc_lr: 0.03}\n"))
          .bc_lr,
      0.03);
  const std::string shipped = HAIRL_MODEL_DIR "/../config/hairl.yaml";
  EXPECT_FALSE(read_trainer_config(Config::from_file(shipped), "walker2d")
                   .bc_pretrain_fits_std);
  // Unknown keys in a section, and a section that would change the task,
  // are refused by name.
  const auto message = [](const std::string& yaml) {
    try {
      read_trainer_config(Config::from_string(yaml), "walker2d");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("walker2d: {bc_lrr: 0.1}\n").find("bc_lrr"),
            std::string::npos);
  EXPECT_NE(message("walker2d: {task: hopper}\n").find("task"),
            std::string::npos);
  EXPECT_NE(message("walker: {bc_lr: 0.1}\n").find("walker"),
            std::string::npos);
}

TEST(Trainer, RefusesDemosOfAnotherTask) {
  const Demonstrations walker = scripted_demos("walker2d", 1, 20);
  EXPECT_THROW(Trainer(tiny_config("hairl"), walker, HAIRL_MODEL_DIR,
                       fresh_dir("wrong_task")),
               std::invalid_argument);
  Demonstrations empty;
  empty.task = "hopper";
  EXPECT_THROW(
      Trainer(tiny_config("hairl"), empty, HAIRL_MODEL_DIR, fresh_dir("none")),
      std::invalid_argument);
  // An episode without a step (terminal at its first observation) is named.
  Demonstrations stepless = scripted_demos("hopper", 2, 20);
  stepless.episodes[1].observations.resize(0, stepless.observation_size);
  stepless.episodes[1].actions.resize(0, stepless.action_size);
  stepless.episodes[1].rewards.resize(0);
  try {
    Trainer(tiny_config("hairl"), stepless, HAIRL_MODEL_DIR,
            fresh_dir("stepless"));
    ADD_FAILURE() << "an episode without a step was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'scripted#1' has no step"),
              std::string::npos)
        << e.what();
  }
}

// Demos that never end by termination against a policy that falls: the
// discriminator learns that the absorbing state is the policy's, so with the
// paper's logit reward ending an episode costs; without absorbing it is 0.
TEST(Trainer, LearnsThatFallingIsThePolicys) {
  Demonstrations demos = scripted_demos("hopper", 2, 60);
  for (DemoEpisode& e : demos.episodes) e.terminated = false;
  for (const bool absorbing : {true, false}) {
    SCOPED_TRACE(absorbing);
    TrainerConfig config = tiny_config("hairl");
    config.airl_reward = "logit";
    config.absorbing = absorbing;
    config.discriminator_every = 1;
    config.discriminator_epochs = 5;
    config.iterations = 3;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR,
                    fresh_dir("absorbing" + std::to_string(absorbing)));
    std::atomic<bool> stop{false};
    std::vector<double> absorbing_rewards;
    run_training(trainer, stop, [&](const TrainerProgress& p) {
      absorbing_rewards.push_back(p.absorbing_reward);
    });
    ASSERT_EQ(absorbing_rewards.size(), 3u);
    if (absorbing) {
      // Starts at logit 0 and falls with every update.
      EXPECT_LT(absorbing_rewards[0], 0.0);
      EXPECT_LT(absorbing_rewards[2], absorbing_rewards[0]);
    } else {
      for (double r : absorbing_rewards) EXPECT_TRUE(std::isnan(r));
    }
  }
}

// The log-std bound follows its schedule, and the saved policy carries it.
TEST(Trainer, AnnealsTheLogStdBound) {
  TrainerConfig config = tiny_config("hairl");
  config.policy.log_std_max = 0.0;
  config.log_std_max_drop = 2.0;
  config.iterations = 4;
  Trainer trainer(config, scripted_demos("hopper", 2, 60), HAIRL_MODEL_DIR,
                  fresh_dir("anneal"));
  std::atomic<bool> stop{false};
  std::vector<double> bounds;
  run_training(trainer, stop, [&](const TrainerProgress&) {
    bounds.push_back(trainer.policy()->config().log_std_max);
  });
  EXPECT_EQ(bounds, (std::vector<double>{0.0, -0.5, -1.0, -1.5}));
  EXPECT_DOUBLE_EQ(
      load_policy(trainer.files().policy).policy->config().log_std_max, -1.5);
  EXPECT_THROW(trainer.policy()->set_log_std_max(-30.0), std::invalid_argument);
  config.log_std_max_drop = -0.5;  // would raise the bound
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config.log_std_max_drop = 25.0;  // below log_std_min
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

// The warm start's behaviour cloning fits the low level's std to the demos'
// residual, unless bc_pretrain_fits_std is false: then only the means move and
// the std stays near where it starts.
TEST(Trainer, WarmStartFitsTheStdOnlyWhenAsked) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  const DemoMatrix& first = demos.episodes[0].observations;
  const torch::Tensor observations = demo_tensor(first);
  const auto mean_log_std = [&](int epochs, bool fits_std) {
    TrainerConfig config = tiny_config("hairl");
    config.policy.log_std_max = -1.0;
    config.policy.log_std_init = -0.5;
    config.bc_pretrain_epochs = epochs;
    config.bc_pretrain_fits_std = fits_std;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, fresh_dir("warm_std"));
    torch::NoGradGuard no_grad;
    Policy policy = trainer.policy();
    const torch::Tensor option = torch::zeros({first.rows()}, torch::kLong);
    return policy->action_distribution(policy->normalize(observations), option)
        .log_std.mean()
        .item<double>();
  };
  const double start = mean_log_std(0, true);
  const double fitted = mean_log_std(300, true);
  const double kept = mean_log_std(300, false);
  RecordProperty("log_std", std::to_string(start) + " " +
                                std::to_string(fitted) + " " +
                                std::to_string(kept));
  EXPECT_LT(fitted, start - 0.5);
  EXPECT_NEAR(kept, start, 0.2);
}

// bc_interleave_epochs clones the demos after every PPO update: the policy's
// mean actions end nearer the demos' than PPO alone leaves them.
TEST(Trainer, InterleavedCloningPullsTheMeansToTheDemos) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  const torch::Tensor observations =
      demo_tensor(demos.episodes[0].observations);
  const torch::Tensor actions = demo_tensor(demos.episodes[0].actions);
  const auto action_error = [&](int epochs) {
    TrainerConfig config = tiny_config("airl");  // flat: one mean per state
    config.bc_interleave_epochs = epochs;
    config.iterations = 4;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR,
                    fresh_dir("interleave" + std::to_string(epochs)));
    std::atomic<bool> stop{false};
    run_training(trainer, stop, [&](const TrainerProgress& p) {
      EXPECT_EQ(std::isfinite(p.bc_loss), epochs > 0);
    });
    torch::NoGradGuard no_grad;
    Policy policy = trainer.policy();
    const torch::Tensor option = torch::zeros({actions.size(0)}, torch::kLong);
    const torch::Tensor mean =
        policy->action_distribution(policy->normalize(observations), option)
            .mean;
    return (mean.clamp(-1, 1) - actions.clamp(-1, 1))
        .pow(2)
        .mean()
        .item<double>();
  };
  const double alone = action_error(0);
  const double cloned = action_error(5);
  RecordProperty("action_mse",
                 std::to_string(alone) + " " + std::to_string(cloned));
  EXPECT_LT(cloned, 0.5 * alone);
}

// discriminator_max_accuracy stops an update once the discriminator tells
// that share of its samples apart: a bound near chance stops whole updates
// (no epoch, so no loss), unless discriminator_min_epochs makes every update
// run some; without the bound every update trains.
TEST(Trainer, StopsTheDiscriminatorAtItsAccuracyBound) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  struct Case {
    std::string algo, gate;
    double bound;
    int min_epochs;
  };
  // GAIL's discriminator: AIRL's D starts near chance under log pi's offset.
  for (const Case& c :
       {Case{"hgail", "d", 0.6, 0}, Case{"hgail", "d", 0.6, 1},
        Case{"hgail", "d", 1.0, 0}, Case{"hgail", "d_and_f", 0.6, 0}}) {
    const std::string name = c.algo + c.gate + std::to_string(c.bound) +
                             std::to_string(c.min_epochs);
    SCOPED_TRACE(name);
    const double bound = c.bound;
    const int min_epochs = c.min_epochs;
    TrainerConfig config = tiny_config(c.algo);
    config.discriminator_every = 1;
    config.discriminator_epochs = 5;
    config.discriminator_max_accuracy = bound;
    config.discriminator_gate = c.gate;
    config.discriminator_min_epochs = min_epochs;
    config.iterations = 4;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, fresh_dir("gate" + name));
    std::atomic<bool> stop{false};
    int stopped = 0;
    run_training(trainer, stop, [&](const TrainerProgress& p) {
      ASSERT_TRUE(std::isfinite(p.expert_accuracy));
      ASSERT_TRUE(std::isfinite(p.f_accuracy));
      if (std::isnan(p.discriminator_loss)) {
        ++stopped;
        const double d = (p.expert_accuracy + p.policy_accuracy) / 2;
        EXPECT_GE(d, bound);
        if (c.gate == "d_and_f") {
          EXPECT_GE(p.f_accuracy, bound);
        }
      }
    });
    if (bound < 1 && min_epochs == 0) {
      EXPECT_GE(stopped, 1);
    } else {
      EXPECT_EQ(stopped, 0);
    }
  }
  TrainerConfig config;
  config.discriminator_max_accuracy = 0.5;  // chance: would never train
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config = TrainerConfig();
  config.discriminator_min_epochs = config.discriminator_epochs + 1;
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

// A policy with a tiny std gives its own actions a high log pi and the
// expert's a low one, so AIRL's D tells them apart whatever f is: the d gate
// then stops the first update, while d_and_f trains f until f alone
// separates the samples too.
TEST(Trainer, TheDAndFGateTrainsFWhileLogPiAloneSeparates) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  for (const std::string gate : {"d", "d_and_f"}) {
    SCOPED_TRACE(gate);
    TrainerConfig config = tiny_config("hairl");
    config.policy.log_std_init = config.policy.log_std_max = -6;
    config.discriminator_every = 1;
    config.discriminator_epochs = 3;
    config.discriminator_max_accuracy = 0.95;
    config.discriminator_gate = gate;
    config.iterations = 3;
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, fresh_dir("dandf" + gate));
    std::atomic<bool> stop{false};
    std::vector<TrainerProgress> log;
    run_training(trainer, stop,
                 [&](const TrainerProgress& p) { log.push_back(p); });
    ASSERT_EQ(log.size(), 3u);
    for (const TrainerProgress& p : log) {
      ASSERT_GE((p.expert_accuracy + p.policy_accuracy) / 2, 0.95);
      if (gate == "d") {
        EXPECT_TRUE(std::isnan(p.discriminator_loss));
      } else {
        EXPECT_TRUE(std::isfinite(p.discriminator_loss));
        EXPECT_LT(p.f_accuracy, 0.95);
      }
    }
  }
}

TEST(Trainer, EveryAlgorithmRunsAndWritesItsFiles) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  for (const std::string& algo : algorithm_names()) {
    SCOPED_TRACE(algo);
    TrainerConfig config = tiny_config(algo);
    config.iterations = 2;
    const std::string dir = fresh_dir("algo_" + algo);
    Trainer trainer(config, demos, HAIRL_MODEL_DIR, dir);
    std::atomic<bool> stop{false};
    int calls = 0;
    run_training(trainer, stop, [&](const TrainerProgress& p) {
      ++calls;
      EXPECT_TRUE(std::isfinite(p.ppo.loss_low));
      if (algorithm(algo).imitation == "bc") {
        EXPECT_TRUE(std::isfinite(p.bc_loss));
      } else if (p.iteration == 1) {
        EXPECT_TRUE(std::isfinite(p.expert_accuracy));
        EXPECT_TRUE(std::isfinite(p.imitation_reward));
      }
    });
    EXPECT_EQ(calls, 2);
    EXPECT_TRUE(trainer.done());
    for (const std::string& file :
         {trainer.files().state, trainer.files().policy, trainer.files().best,
          trainer.files().metrics, trainer.files().config}) {
      EXPECT_TRUE(std::filesystem::exists(file)) << file;
    }
    EXPECT_EQ(trainer.policy()->num_options(),
              algorithm(algo).hierarchical ? 4 : 1);
    // An option policy's report has the sampled-options figures beside the
    // deterministic ones; a flat policy's has no options to sample.
    const Trainer::Report report = trainer.report(2);
    EXPECT_EQ(report.deterministic.returns.size(), 2u);
    std::ifstream result(trainer.files().result);
    const std::string text((std::istreambuf_iterator<char>(result)),
                           std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("final_mean: "), std::string::npos);
    const bool hierarchical = algorithm(algo).hierarchical;
    EXPECT_EQ(report.sampled_options.returns.size(), hierarchical ? 2u : 0u);
    EXPECT_EQ(text.find("sampled_options_mean: ") != std::string::npos,
              hierarchical);
  }
}

// A run's metrics rows but for the wall-clock columns (seconds,
// steps_per_second and the phase times from column 22 on).
std::string metrics_without_times(const std::string& run) {
  std::string out;
  std::istringstream lines(read_all(run + "/metrics.csv"));
  for (std::string line; std::getline(lines, line);) {
    std::istringstream cells(line);
    std::string cell;
    for (int column = 0; std::getline(cells, cell, ','); ++column) {
      if (column != 2 && column != 3 && column < 22) out += cell + ",";
    }
    out += "\n";
  }
  return out;
}

TEST(Trainer, ResumesAKilledRunToTheSameResult) {
  const Demonstrations demos = scripted_demos("hopper", 2, 60);
  const TrainerConfig config = tiny_config("hairl");
  const std::string whole = fresh_dir("whole"), killed = fresh_dir("killed");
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
      // Draws from LibTorch's global generator beside a run (trainer_node's
      // ~evaluate building a policy) change nothing in it.
      torch::randn({16});
    }
  }
  std::unique_ptr<Trainer> resumed = Trainer::resume(killed, HAIRL_MODEL_DIR);
  EXPECT_EQ(resumed->iteration(), 2);
  run_training(*resumed, stop, nullptr);
  EXPECT_TRUE(resumed->done());

  std::unique_ptr<Trainer> reference = Trainer::resume(whole, HAIRL_MODEL_DIR);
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
  config.demo_labels = "check";
  Trainer trainer(config, demos, HAIRL_MODEL_DIR, fresh_dir("patrol_check"));
  double agreement = NAN;
  while (!trainer.done()) {
    const TrainerProgress p = trainer.iterate();
    if (!std::isnan(p.option_agreement)) agreement = p.option_agreement;
  }
  // The labels were not given to it: EM found them (run seeds 1-4 pass), and
  // a figure near 0.5 would mean the E-step did not run or was scored wrongly.
  EXPECT_GT(agreement, 0.9);
  config.demo_labels = "use";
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
