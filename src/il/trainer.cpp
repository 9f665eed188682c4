#include "hairl/il/trainer.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "hairl/core/random.h"
#include "hairl/il/estep.h"
#include "hairl/il/label_agreement.h"
#include "hairl/io/checked_file.h"
#include "hairl/io/checkpoint.h"
#include "hairl/io/learning_curve.h"
#include "hairl/io/metrics.h"
#include "hairl/nn/optimizer_state.h"
#include "hairl/nn/threads.h"
#include "hairl/rl/collector.h"
#include "hairl/rl/reward_scaler.h"
#include "hairl/rl/segments.h"
#include "hairl/sim/task.h"

namespace hairl {

namespace {
constexpr const char* kStateKind = "trainer";
constexpr uint32_t kStateVersion = 1;
// Random streams of a run seeded s: derive_seed(s, stream).
constexpr uint64_t kEnvStream = 1;
constexpr uint64_t kDemoStream = 2;
constexpr uint64_t kSelectionSeedStream = 1000;  // periodic evaluation
constexpr uint64_t kReportSeedStream = 2000;     // evaluate() on request
// Hard-EM rounds that label by the nearest option mean (see estep.h).
constexpr int kNearestMeanRounds = 10;

const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> known = {
      {"hairl", true, "airl", true},  {"option_airl", true, "airl", false},
      {"hgail", true, "gail", true},  {"option_gail", true, "gail", false},
      {"gail", false, "gail", false}, {"airl", false, "airl", false},
      {"bc", false, "bc", false},     {"hbc", true, "bc", false}};
  return known;
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("trainer config: " + message);
}

std::vector<int64_t> as_vector(const torch::Tensor& labels) {
  const torch::Tensor flat = labels.to(torch::kLong).contiguous();
  return {flat.data_ptr<int64_t>(), flat.data_ptr<int64_t>() + flat.numel()};
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

Algorithm algorithm(const std::string& name) {
  for (const Algorithm& a : algorithms()) {
    if (a.name == name) return a;
  }
  std::string names;
  for (const std::string& n : algorithm_names()) {
    names += (names.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown algo '" + name + "'; expected one of " +
                              names);
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const Algorithm& a : algorithms()) names.push_back(a.name);
  return names;
}

void TrainerConfig::validate() const {
  const Algorithm a = algorithm(algo);  // throws for an unknown name
  make_task(task);                      // throws for an unknown task
  require(iterations >= 1, "iterations must be positive");
  require(e_step == "viterbi" || e_step == "posterior",
          "e_step is '" + e_step + "'; expected 'viterbi' or 'posterior'");
  // The posterior learns from the policy's rollouts, and BC collects none.
  require(a.imitation != "bc" || e_step == "viterbi",
          "e_step 'posterior' needs rollouts to train the posterior on; " +
              algo + " collects none: use e_step 'viterbi'");
  require(demo_labels == "use" || demo_labels == "check",
          "demo_labels is '" + demo_labels + "'; expected 'use' or 'check'");
  require(
      airl_reward == "logit" || airl_reward == "d" || airl_reward == "softplus",
      "airl_reward is '" + airl_reward +
          "'; expected 'logit', 'd' or 'softplus'");
  require(airl_temperature > 0, "airl_temperature must be positive");
  require(airl_option_temperature >= 0, "airl_option_temperature must be >= 0");
  require(
      airl_log_pi == "sampled" || airl_log_pi == "executed",
      "airl_log_pi is '" + airl_log_pi + "'; expected 'sampled' or 'executed'");
  require(argmax_option_envs >= 0 && argmax_option_envs < ppo.envs,
          "argmax_option_envs is " + std::to_string(argmax_option_envs) +
              "; expected 0 to ppo.envs - 1 (" + std::to_string(ppo.envs - 1) +
              "): the high level learns from the other environments");
  require(log_std_max_drop >= 0 &&
              policy.log_std_max - log_std_max_drop > policy.log_std_min,
          "log_std_max_drop must be >= 0 and keep the bound above "
          "policy.log_std_min");
  require(il_weight >= 0 && di_weight >= 0 && di_entropy >= 0,
          "il_weight, di_weight and di_entropy must be >= 0");
  require(discriminator_every >= 1 && discriminator_epochs >= 1 &&
              discriminator_minibatch >= 1,
          "discriminator_every, _epochs and _minibatch must be positive");
  require(discriminator_max_accuracy > 0.5 && discriminator_max_accuracy <= 1,
          "discriminator_max_accuracy must be in (0.5, 1]");
  require(discriminator_gate == "d" || discriminator_gate == "d_and_f",
          "discriminator_gate is '" + discriminator_gate +
              "'; expected 'd' or 'd_and_f'");
  require(discriminator_min_epochs >= 0 &&
              discriminator_min_epochs <= discriminator_epochs,
          "discriminator_min_epochs is " +
              std::to_string(discriminator_min_epochs) + "; expected 0 to " +
              "discriminator_epochs (" + std::to_string(discriminator_epochs) +
              ")");
  require(discriminator_lr > 0 && posterior_lr > 0 && bc_lr > 0,
          "learning rates must be positive");
  require(discriminator_weight_decay >= 0 && gradient_penalty >= 0,
          "discriminator_weight_decay and gradient_penalty must be >= 0");
  require(bc_pretrain_epochs >= 0 && bc_interleave_epochs >= 0,
          "bc_pretrain_epochs and bc_interleave_epochs must be >= 0");
  require(posterior_epochs >= 1 && bc_epochs >= 1 && bc_minibatch >= 1,
          "posterior_epochs, bc_epochs and bc_minibatch must be positive");
  require(eval_every >= 1 && eval_episodes >= 1 && final_episodes >= 1 &&
              checkpoint_every >= 1 && threads.count >= 0,
          "eval_every, eval_episodes, final_episodes and checkpoint_every "
          "must be positive, threads auto or positive");
  require(eval_episodes <= kMaxEvaluationEpisodes &&
              final_episodes <= kMaxEvaluationEpisodes,
          "eval_episodes and final_episodes must be at most " +
              std::to_string(kMaxEvaluationEpisodes));
}

TrainerConfig read_trainer_config(const Config& config,
                                  const std::string& task) {
  TrainerConfig trainer;
  std::vector<std::string> known = {"policy", "ppo", "discriminator",
                                    "posterior"};
  detail::KeyCollector keys;
  trainer.visit(keys);
  known.insert(known.end(), keys.keys.begin(), keys.keys.end());
  const auto read = [&trainer](const Config& settings) {
    detail::ConfigReader reader{settings};
    trainer.visit(reader);
    read_config(settings.section("policy"), trainer.policy);
    read_config(settings.section("ppo"), trainer.ppo);
    read_config(settings.section("discriminator"), trainer.discriminator);
    read_config(settings.section("posterior"), trainer.posterior);
  };
  std::vector<std::string> known_with_tasks = known;
  const std::vector<std::string> tasks = task_names();
  known_with_tasks.insert(known_with_tasks.end(), tasks.begin(), tasks.end());
  config.check_keys(known_with_tasks);
  read(config);
  if (!task.empty()) trainer.task = task;
  if (std::find(tasks.begin(), tasks.end(), trainer.task) != tasks.end() &&
      config.has(trainer.task)) {
    const Config overrides = config.section(trainer.task);
    known.erase(std::find(known.begin(), known.end(), "task"));
    overrides.check_keys(known);  // a task's section cannot change the task
    read(overrides);
  }
  trainer.validate();
  return trainer;
}

std::string trainer_config_to_yaml(const TrainerConfig& config) {
  std::string yaml = config_to_yaml(config);
  auto section = [&yaml](const char* name, const std::string& body) {
    yaml += std::string(name) + ":\n";
    std::istringstream lines(body);
    for (std::string line; std::getline(lines, line);) {
      yaml += "  " + line + "\n";
    }
  };
  section("policy", config_to_yaml(config.policy));
  section("ppo", config_to_yaml(config.ppo));
  section("discriminator", config_to_yaml(config.discriminator));
  section("posterior", config_to_yaml(config.posterior));
  return yaml;
}

RunFiles::RunFiles(std::string dir)
    : folder(std::move(dir)),
      state(folder + "/state.pt"),
      policy(folder + "/policy.pt"),
      best(folder + "/best.pt"),
      metrics(folder + "/metrics.csv"),
      curve(folder + "/curve.png"),
      config(folder + "/config.yaml"),
      result(folder + "/result.yaml") {}

struct Trainer::State {
  TrainerConfig config;
  Algorithm algo;
  RunFiles files{""};
  std::string model_dir;
  std::shared_ptr<const Task> task;
  ModelPtr model;
  std::unique_ptr<Collector> collector;
  Policy policy;
  std::unique_ptr<Ppo> ppo;
  std::unique_ptr<RewardScaler> scaler;
  Discriminator discriminator{nullptr};
  std::unique_ptr<torch::optim::Adam> discriminator_optimizer;
  Posterior posterior{nullptr};
  // Every draw of the run after build() (rollouts, shuffles, the posterior
  // E-step): a generator of its own, so that other users of LibTorch's
  // default one in the process (trainer_node's ~evaluate building a policy)
  // leave the run unchanged. build() starts it where the default generator,
  // seeded by the run's seed, stands after the networks' initialisation.
  at::Generator generator;
  std::unique_ptr<torch::optim::Adam> posterior_optimizer;
  std::unique_ptr<torch::optim::Adam> bc_optimizer;
  std::unique_ptr<CsvLog> log;

  // The training demos: raw observations and actions, episode after
  // episode, with the demonstrator's option labels when annotated.
  // Demo actions are clipped to the control range on loading: the robot
  // executed the clipped action, and an expert's unclipped means (Hopper's
  // reach 4) would let the discriminator tell it from any policy by values
  // that change nothing in the simulation.
  torch::Tensor demo_observations, demo_actions, demo_labels;
  // The demos' own labels when demo_labels is "check" (undefined otherwise).
  torch::Tensor demo_true_labels;
  std::unique_ptr<ControlLimits> limits;  // the control range
  Segments demo_segments;
  int64_t demo_terminations = 0;  // demo episodes that ended by termination
  double demo_return = NAN;

  int iteration = 0;
  uint64_t env_steps = 0;
  double seconds = 0;  // over every session of the run
  double best_return = -INFINITY;

  bool trains_posterior() const {
    return algo.hierarchical &&
           (algo.directed_info || config.e_step == "posterior");
  }
  int options() const { return policy->num_options(); }

  void build();
  torch::Tensor demo_options(const torch::Tensor& normalized,
                             const std::string& e_step, TrainerProgress& p);
  void train_discriminator(const Rollout& rollout,
                           const torch::Tensor& demo_normalized,
                           const torch::Tensor& labels, TrainerProgress& p);
  torch::Tensor imitation_rewards(const Rollout& rollout);
  // The policy's reward for a discriminator logit (by algo, airl_reward).
  torch::Tensor reward_of(const torch::Tensor& logit) const;
  // tau_H log pi_H + tau log pi_L, the policy's term in AIRL's D, for
  // samples whose log pi_L of the sampled action is `log_prob_low`. With
  // airl_log_pi "executed", log pi_L is that of the `executed` action under
  // the policy's Gaussian at (`normalized`, `options`) instead.
  torch::Tensor airl_log_pi(const torch::Tensor& log_prob_high,
                            const torch::Tensor& log_prob_low,
                            const torch::Tensor& normalized,
                            const torch::Tensor& options,
                            const torch::Tensor& executed) const;
  torch::Tensor train_posterior(const Rollout& rollout, TrainerProgress& p);
  // fit_std false: the low level's log-std gets no gradient (only the means
  // are fitted).
  void behaviour_cloning(int epochs, torch::optim::Adam& optimizer,
                         const std::string& e_step, bool fit_std,
                         TrainerProgress& p);
  void save_state() const;
  // Throws std::runtime_error naming the network an update left with a
  // non-finite parameter, before anything of it is saved: state.pt keeps
  // the last good checkpoint.
  void check_finite() const;
  void load_state(torch::serialize::InputArchive& archive);
};

// Everything but the demos and the step counters, from the configuration.
void Trainer::State::build() {
  algo = algorithm(config.algo);
  config.policy.kind = algo.hierarchical ? "option" : "flat";
  const int threads = config.threads.resolve();
  set_compute_threads(1);  // updates on one thread: see nn/threads.h
  torch::manual_seed(config.seed);
  task = make_task(config.task);
  model = load_model(model_dir + "/" + task->model_file());
  collector = std::make_unique<Collector>(model, task, config.ppo.envs,
                                          derive_seed(config.seed, kEnvStream),
                                          threads);
  policy = make_policy(collector->observation_size(), collector->action_size(),
                       config.policy);
  policy->eval();
  PpoConfig ppo_config = config.ppo;
  if (algo.directed_info) ppo_config.entropy_high += config.di_entropy;
  ppo = std::make_unique<Ppo>(policy, ppo_config);
  scaler = std::make_unique<RewardScaler>(config.ppo.envs, config.ppo.gamma);
  if (algo.imitation == "bc" || config.bc_interleave_epochs > 0) {
    std::vector<torch::Tensor> params = policy->high_level_parameters();
    for (const auto& t : policy->low_level_parameters()) params.push_back(t);
    bc_optimizer = std::make_unique<torch::optim::Adam>(
        params, torch::optim::AdamOptions(config.bc_lr));
  }
  if (algo.imitation != "bc") {
    discriminator =
        Discriminator(collector->observation_size(), collector->action_size(),
                      algo.hierarchical ? options() : 0, config.discriminator);
    discriminator->eval();
    discriminator_optimizer = std::make_unique<torch::optim::Adam>(
        discriminator->parameters(),
        torch::optim::AdamOptions(config.discriminator_lr)
            .weight_decay(config.discriminator_weight_decay));
  }
  limits = std::make_unique<ControlLimits>(*model);
  if (trains_posterior()) {
    posterior =
        Posterior(collector->observation_size(), options(), config.posterior);
    posterior_optimizer = std::make_unique<torch::optim::Adam>(
        posterior->parameters(),
        torch::optim::AdamOptions(config.posterior_lr));
  }
  generator = at::detail::getDefaultCPUGenerator().clone();
}

Trainer::Trainer(std::unique_ptr<State> state) : s_(std::move(state)) {}
Trainer::~Trainer() = default;

Trainer::Trainer(const TrainerConfig& config, const Demonstrations& demos,
                 const std::string& model_dir, const std::string& output_dir)
    : s_(std::make_unique<State>()) {
  config.validate();
  State& s = *s_;
  s.config = config;
  s.model_dir = model_dir;
  s.files = RunFiles(output_dir);
  if (std::filesystem::exists(s.files.state)) {
    throw std::invalid_argument("'" + output_dir +
                                "' already holds a run (state.pt): resume it "
                                "or choose another output folder");
  }
  s.build();
  if (demos.episodes.empty()) {
    throw std::invalid_argument(
        "no demonstrations: at least one episode is "
        "needed");
  }
  for (const DemoEpisode& e : demos.episodes) {
    if (e.length() == 0) {
      throw std::invalid_argument("demonstration episode '" + e.source +
                                  "' has no step; every episode needs at "
                                  "least one (observation, action) pair");
    }
  }
  if (demos.task != config.task ||
      demos.observation_size != s.collector->observation_size() ||
      demos.action_size != s.collector->action_size()) {
    throw std::invalid_argument(
        "the demonstrations are of " + demos.task + " (" +
        std::to_string(demos.observation_size) + " observations, " +
        std::to_string(demos.action_size) + " actions); the run trains " +
        config.task + " (" + std::to_string(s.collector->observation_size()) +
        ", " + std::to_string(s.collector->action_size()) + ")");
  }
  // Whole episodes in a seeded order until demo_steps steps.
  std::vector<size_t> order(demos.episodes.size());
  std::iota(order.begin(), order.end(), 0);
  Rng rng(derive_seed(config.seed, kDemoStream));
  for (size_t i = order.size(); i > 1; --i) {
    std::swap(order[i - 1], order[rng.next_u64() % i]);
  }
  std::vector<const DemoEpisode*> chosen;
  int64_t steps = 0;
  for (size_t i : order) {
    if (config.demo_steps > 0 &&
        static_cast<uint64_t>(steps) >= config.demo_steps) {
      break;
    }
    chosen.push_back(&demos.episodes[i]);
    steps += demos.episodes[i].length();
  }
  const bool annotated = s.algo.hierarchical && demos.annotated();
  s.demo_observations = torch::empty({steps, demos.observation_size});
  s.demo_actions = torch::empty({steps, demos.action_size});
  torch::Tensor labels;
  if (annotated) labels = torch::empty({steps}, torch::kLong);
  double total_return = 0;
  bool has_rewards = true;
  int64_t row = 0;
  for (const DemoEpisode* e : chosen) {
    const int64_t length = e->length();
    s.demo_segments.starts.push_back(row);
    s.demo_segments.lengths.push_back(length);
    s.demo_observations.narrow(0, row, length)
        .copy_(torch::from_blob(const_cast<double*>(e->observations.data()),
                                {length, demos.observation_size},
                                torch::kDouble));
    s.demo_actions.narrow(0, row, length)
        .copy_(torch::from_blob(const_cast<double*>(e->actions.data()),
                                {length, demos.action_size}, torch::kDouble));
    if (annotated) {
      for (int64_t t = 0; t < length; ++t) {
        if (e->options[t] < 0 || e->options[t] >= s.options()) {
          throw std::invalid_argument(
              e->source + " has option label " + std::to_string(e->options[t]) +
              " at step " + std::to_string(t) + "; the policy has options 0.." +
              std::to_string(s.options() - 1));
        }
        labels[row + t] = e->options[t];
      }
    }
    has_rewards &= e->rewards.size() == length;
    total_return += e->total_reward();
    s.demo_terminations += e->terminated;
    row += length;
  }
  if (annotated) {
    (config.demo_labels == "use" ? s.demo_labels : s.demo_true_labels) = labels;
  }
  if (has_rewards) s.demo_return = total_return / chosen.size();
  if (!s.demo_observations.isfinite().all().item<bool>() ||
      !s.demo_actions.isfinite().all().item<bool>()) {
    throw std::invalid_argument(
        "the demonstrations hold a non-finite observation or action");
  }
  s.demo_actions = s.limits->clip(s.demo_actions);
  // Behaviour cloning starts from the demos' statistics (pure BC never
  // rolls out).
  if (s.algo.imitation == "bc" || config.bc_pretrain_epochs > 0) {
    s.policy->update_normalizer(s.demo_observations);
  }
  if (s.algo.imitation != "bc" && config.bc_pretrain_epochs > 0) {
    // A warm start: behaviour cloning (EM with Viterbi for options), one
    // epoch per E-step.
    std::vector<torch::Tensor> params = s.policy->high_level_parameters();
    for (const auto& t : s.policy->low_level_parameters()) params.push_back(t);
    torch::optim::Adam adam(params, torch::optim::AdamOptions(config.bc_lr));
    TrainerProgress ignored;
    // Before the posterior has seen a rollout only Viterbi can label; the
    // first rounds label k-means-like, so that the options split.
    for (int e = 0; e < config.bc_pretrain_epochs; ++e) {
      s.behaviour_cloning(1, adam,
                          e < kNearestMeanRounds ? "nearest_mean" : "viterbi",
                          config.bc_pretrain_fits_std, ignored);
    }
  }

  std::filesystem::create_directories(output_dir);
  std::filesystem::remove(s.files.metrics);  // a fresh run's own log
  s.log = std::make_unique<CsvLog>(s.files.metrics, progress_columns());
  write_file_atomically(s.files.config, trainer_config_to_yaml(s.config));
}

std::unique_ptr<Trainer> Trainer::resume(const std::string& output_dir,
                                         const std::string& model_dir) {
  auto s = std::make_unique<State>();
  s->files = RunFiles(output_dir);
  s->model_dir = model_dir;
  if (!std::filesystem::is_directory(output_dir)) {
    throw CheckpointError("no run in '" + output_dir +
                          "': the folder does not exist");
  }
  if (!std::filesystem::exists(s->files.state)) {
    throw CheckpointError("no run in '" + output_dir +
                          "': it holds no state.pt (a run writes one at its "
                          "first checkpoint)");
  }
  const std::string payload =
      read_checked_file(s->files.state, kStateKind, kStateVersion);
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(payload.data(), payload.size());
    c10::IValue config;
    archive.read("config", config);
    s->config = read_trainer_config(
        Config::from_string(config.toStringRef(), s->files.state + ": config"));
    s->build();
    s->load_state(archive);
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    std::string what = e.what();
    throw CheckpointError(
        "trainer state '" + s->files.state +
        "' cannot be resumed: " + what.substr(0, what.find('\n')));
  }
  s->log = std::make_unique<CsvLog>(s->files.metrics, progress_columns(),
                                    s->iteration);
  return std::unique_ptr<Trainer>(new Trainer(std::move(s)));
}

bool Trainer::done() const { return s_->iteration >= s_->config.iterations; }

void Trainer::set_iterations(int iterations) {
  if (iterations < s_->iteration || iterations < 1) {
    throw std::invalid_argument(
        "iterations " + std::to_string(iterations) + ": the run in '" +
        s_->files.folder + "' has done " + std::to_string(s_->iteration) +
        "; expected at least that many (and at least 1)");
  }
  s_->config.iterations = iterations;
  write_file_atomically(s_->files.config, trainer_config_to_yaml(s_->config));
}
const TrainerConfig& Trainer::config() const { return s_->config; }
const RunFiles& Trainer::files() const { return s_->files; }
int Trainer::iteration() const { return s_->iteration; }
Policy Trainer::policy() const { return s_->policy; }

EpisodeStats Trainer::evaluate(int episodes, ActMode mode) const {
  return evaluate_policy(*s_->policy, s_->model, s_->task, episodes,
                         derive_seed(s_->config.seed, kReportSeedStream), mode);
}

Trainer::Report Trainer::report(int episodes) const {
  Report report;
  report.deterministic = evaluate(episodes, ActMode::kDeterministic);
  if (s_->policy->num_options() > 1) {
    report.sampled_options = evaluate(episodes, ActMode::kSampledOptions);
  }
  const EpisodeStats& stats = report.deterministic;
  const EpisodeStats& sampled = report.sampled_options;
  const State& s = *s_;
  std::ostringstream out;
  out.precision(10);
  out << "task: " << s.config.task << "\nalgo: " << s.config.algo
      << "\nseed: " << s.config.seed << "\niterations: " << s.iteration
      << "\nenv_steps: " << s.env_steps << "\nseconds: " << s.seconds
      << "\ndemo_steps: " << s.demo_observations.size(0)
      << "\ndemo_return: " << s.demo_return
      << "\nbest_eval_return: " << s.best_return
      << "\nfinal_episodes: " << stats.returns.size()
      << "\nfinal_mean: " << stats.mean() << "\nfinal_std: " << stats.std()
      << "\nfinal_min: " << stats.min() << "\nfinal_max: " << stats.max();
  if (s.task->has_goal()) {
    out << "\nfinal_success_rate: " << stats.success_rate();
  }
  if (!std::isnan(stats.option_agreement)) {
    out << "\nfinal_option_agreement: " << stats.option_agreement;
  }
  if (!sampled.returns.empty()) {
    out << "\nsampled_options_mean: " << sampled.mean()
        << "\nsampled_options_std: " << sampled.std()
        << "\nsampled_options_min: " << sampled.min()
        << "\nsampled_options_max: " << sampled.max();
    if (s.task->has_goal()) {
      out << "\nsampled_options_success_rate: " << sampled.success_rate();
    }
  }
  out << "\npolicy: " << s.files.policy << "\n";
  write_file_atomically(s.files.result, out.str());
  return report;
}

std::vector<std::vector<int64_t>> Trainer::infer_options(
    const Demonstrations& demos) const {
  const State& s = *s_;
  if (demos.observation_size != s.policy->observation_size() ||
      demos.action_size != s.policy->action_size()) {
    throw std::invalid_argument(
        "infer_options: the demonstrations have other sizes than the policy");
  }
  std::vector<std::vector<int64_t>> labels;
  for (const DemoEpisode& e : demos.episodes) {
    const int64_t length = e.length();
    const torch::Tensor obs =
        torch::from_blob(const_cast<double*>(e.observations.data()),
                         {length, demos.observation_size}, torch::kDouble);
    const torch::Tensor actions =
        torch::from_blob(const_cast<double*>(e.actions.data()),
                         {length, demos.action_size}, torch::kDouble)
            .to(torch::kFloat);
    Segments one;
    one.starts = {0};
    one.lengths = {length};
    const torch::Tensor options = viterbi_options(
        *s.policy, s.policy->normalize(obs), s.limits->clip(actions), one);
    labels.emplace_back(options.data_ptr<int64_t>(),
                        options.data_ptr<int64_t>() + length);
  }
  return labels;
}

double Trainer::demo_return() const { return s_->demo_return; }
double Trainer::best_return() const { return s_->best_return; }
size_t Trainer::demo_episodes() const {
  return s_->demo_segments.lengths.size();
}
int64_t Trainer::demo_steps() const { return s_->demo_observations.size(0); }

torch::Tensor Trainer::State::demo_options(const torch::Tensor& normalized,
                                           const std::string& e_step,
                                           TrainerProgress& p) {
  if (!algo.hierarchical) {
    return torch::zeros({normalized.size(0)}, torch::kLong);
  }
  if (demo_labels.defined()) return demo_labels;  // annotated: no E-step
  const auto start = Clock::now();
  torch::Tensor labels;
  if (e_step == "nearest_mean") {
    labels = nearest_mean_options(*policy, normalized, demo_actions);
  } else if (e_step == "viterbi") {
    labels = viterbi_options(*policy, normalized, demo_actions, demo_segments);
  } else {
    labels = posterior->sample(normalized, demo_segments, generator);
  }
  p.time_e_step += since(start);
  if (demo_true_labels.defined()) {
    p.option_agreement = many_to_one_agreement(
        as_vector(labels), as_vector(demo_true_labels), options());
  }
  return labels;
}

void Trainer::State::train_discriminator(const Rollout& rollout,
                                         const torch::Tensor& demo_normalized,
                                         const torch::Tensor& labels,
                                         TrainerProgress& p) {
  const bool airl = algo.imitation == "airl";
  const torch::Tensor demo_prev =
      previous_options(labels, demo_segments, policy->initial_option());
  // The discriminator sees the executed actions.
  const torch::Tensor policy_actions = limits->clip(rollout.actions);
  // log pi of each sample under the current policy (AIRL's D needs it).
  torch::Tensor demo_log_pi, policy_log_pi;
  if (airl) {
    torch::NoGradGuard no_grad;
    const PolicyEvaluation ev = hairl::evaluate(
        *policy, demo_normalized, demo_prev, labels, demo_actions);
    demo_log_pi = airl_log_pi(ev.log_prob_high, ev.log_prob_low,
                              demo_normalized, labels, demo_actions);
    policy_log_pi =
        airl_log_pi(rollout.log_prob_high, rollout.log_prob_low,
                    rollout.observations, rollout.options, policy_actions);
  }
  const int64_t policy_rows = rollout.observations.size(0);
  const int64_t demo_rows = demo_normalized.size(0);
  // Absorbing states weigh as often as terminations occur per step.
  const double policy_absorbing =
      rollout.terminated.sum().item<double>() / policy_rows;
  const double demo_absorbing =
      static_cast<double>(demo_terminations) / demo_rows;
  // The shares of this update's samples, expert and policy, that D tells
  // apart, and f's own best-threshold accuracy (what f adds to log pi).
  struct Accuracy {
    double expert = NAN, policy = NAN, f = NAN;
  };
  const auto accuracy = [&] {
    torch::NoGradGuard no_grad;
    const torch::Tensor expert_f = discriminator->forward(
        demo_normalized, demo_prev, labels, demo_actions);
    const torch::Tensor policy_f =
        discriminator->forward(rollout.observations, rollout.prev_options,
                               rollout.options, policy_actions);
    torch::Tensor expert_logit = expert_f, policy_logit = policy_f;
    if (airl) {
      expert_logit = expert_f - demo_log_pi;
      policy_logit = policy_f - policy_log_pi;
    }
    return Accuracy{(expert_logit > 0).to(torch::kDouble).mean().item<double>(),
                    (policy_logit < 0).to(torch::kDouble).mean().item<double>(),
                    best_threshold_accuracy(expert_f, policy_f)};
  };
  const auto gate_value = [&](const Accuracy& a) {
    const double d = (a.expert + a.policy) / 2;
    return config.discriminator_gate == "d_and_f" ? std::min(d, a.f) : d;
  };
  // Gated, the accuracy is measured before each epoch; the last measure is
  // the update's result.
  const bool gated = config.discriminator_max_accuracy < 1;
  Accuracy shares;
  if (gated) shares = accuracy();
  const int64_t batch = config.discriminator_minibatch;
  discriminator->train();
  double loss_sum = 0;
  int batches = 0;
  for (int epoch = 0; epoch < config.discriminator_epochs; ++epoch) {
    if (gated && epoch >= config.discriminator_min_epochs &&
        gate_value(shares) >= config.discriminator_max_accuracy) {
      break;
    }
    loss_sum = 0;  // the last epoch's mean is reported
    batches = 0;
    const torch::Tensor policy_order =
        torch::randperm(policy_rows, generator, torch::kLong);
    torch::Tensor demo_order =
        torch::randperm(demo_rows, generator, torch::kLong);
    int64_t demo_next = 0;
    for (int64_t start = 0; start < policy_rows; start += batch) {
      const int64_t size = std::min(batch, policy_rows - start);
      const torch::Tensor pi = policy_order.narrow(0, start, size);
      // Expert rows cycle through their own shuffled order.
      std::vector<torch::Tensor> parts;
      for (int64_t need = size; need > 0;) {
        if (demo_next == demo_rows) {
          demo_order = torch::randperm(demo_rows, generator, torch::kLong);
          demo_next = 0;
        }
        const int64_t take = std::min(need, demo_rows - demo_next);
        parts.push_back(demo_order.narrow(0, demo_next, take));
        demo_next += take;
        need -= take;
      }
      const torch::Tensor ei = torch::cat(parts);
      torch::Tensor expert_obs = demo_normalized.index_select(0, ei);
      torch::Tensor expert_act = demo_actions.index_select(0, ei);
      const bool penalise = config.gradient_penalty > 0;
      if (penalise) {
        expert_obs.requires_grad_(true);
        expert_act.requires_grad_(true);
      }
      const torch::Tensor expert_f =
          discriminator->forward(expert_obs, demo_prev.index_select(0, ei),
                                 labels.index_select(0, ei), expert_act);
      const torch::Tensor policy_f =
          discriminator->forward(rollout.observations.index_select(0, pi),
                                 rollout.prev_options.index_select(0, pi),
                                 rollout.options.index_select(0, pi),
                                 policy_actions.index_select(0, pi));
      torch::Tensor expert_logit = expert_f, policy_logit = policy_f;
      if (airl) {
        expert_logit = expert_f - demo_log_pi.index_select(0, ei);
        policy_logit = policy_f - policy_log_pi.index_select(0, pi);
      }
      torch::Tensor loss =
          -log_d(expert_logit).mean() - log_one_minus_d(policy_logit).mean();
      if (config.absorbing) {
        const torch::Tensor f = discriminator->absorbing();
        loss = loss - demo_absorbing * log_d(f) -
               policy_absorbing * log_one_minus_d(f);
      }
      if (penalise) {
        // Zero-centred penalty on the expert samples' input gradient.
        const auto grads = torch::autograd::grad(
            {expert_f.sum()}, {expert_obs, expert_act}, {}, true, true);
        loss = loss +
               config.gradient_penalty *
                   (grads[0].pow(2).sum(-1) + grads[1].pow(2).sum(-1)).mean();
      }
      discriminator_optimizer->zero_grad();
      loss.backward();
      discriminator_optimizer->step();
      loss_sum += loss.item<double>();
      ++batches;
    }
    if (gated) shares = accuracy();
  }
  discriminator->eval();
  if (!gated) shares = accuracy();
  p.discriminator_loss = batches > 0 ? loss_sum / batches : NAN;
  p.expert_accuracy = shares.expert;
  p.policy_accuracy = shares.policy;
  p.f_accuracy = shares.f;
}

torch::Tensor Trainer::State::imitation_rewards(const Rollout& rollout) {
  torch::NoGradGuard no_grad;
  const torch::Tensor executed = limits->clip(rollout.actions);
  const torch::Tensor f = discriminator->forward(
      rollout.observations, rollout.prev_options, rollout.options, executed);
  // logit(D) = f - log pi = log D - log(1 - D), the paper's AIRL reward.
  const torch::Tensor logit =
      algo.imitation == "gail"
          ? f
          : f - airl_log_pi(rollout.log_prob_high, rollout.log_prob_low,
                            rollout.observations, rollout.options, executed);
  torch::Tensor rewards = reward_of(logit);
  if (config.absorbing) {
    // A terminal step's value: the absorbing state's reward forever after.
    const double gamma = config.ppo.gamma;
    rewards = rewards + rollout.terminated.to(torch::kFloat) *
                            (gamma / (1 - gamma)) *
                            reward_of(discriminator->absorbing());
  }
  return rewards;
}

torch::Tensor Trainer::State::airl_log_pi(const torch::Tensor& log_prob_high,
                                          const torch::Tensor& log_prob_low,
                                          const torch::Tensor& normalized,
                                          const torch::Tensor& options,
                                          const torch::Tensor& executed) const {
  torch::Tensor low = log_prob_low;
  if (config.airl_log_pi == "executed") {
    torch::NoGradGuard no_grad;
    const EvalMode eval_mode(*policy);
    low = clipped_gaussian_log_prob(
        policy->action_distribution(normalized, options), executed,
        limits->low(), limits->high());
  }
  return config.airl_option_temperature * log_prob_high +
         config.airl_temperature * low;
}

torch::Tensor Trainer::State::reward_of(const torch::Tensor& logit) const {
  // GAIL: -log(1 - D).
  if (algo.imitation == "gail") return -log_one_minus_d(logit);
  if (config.airl_reward == "logit") return logit;
  // -log(1 - D) = softplus(logit): positive like D, unbounded above.
  if (config.airl_reward == "softplus") return torch::softplus(logit);
  return torch::sigmoid(logit);
}

torch::Tensor Trainer::State::train_posterior(const Rollout& rollout,
                                              TrainerProgress& p) {
  const auto start = Clock::now();
  const Segments segments = rollout_segments(
      rollout.prev_options, rollout.steps, rollout.envs, options());
  // The bonus is the posterior's view before this iteration's update (its
  // first pass), so the reward does not chase the step just taken.
  torch::Tensor bonus;
  for (int epoch = 0; epoch < config.posterior_epochs; ++epoch) {
    const torch::Tensor log_p = posterior->log_probs(
        rollout.observations, rollout.prev_options, segments);
    if (epoch == 0) {
      bonus =
          log_p.detach().gather(-1, rollout.options.unsqueeze(-1)).squeeze(-1);
    }
    const torch::Tensor loss = torch::nll_loss(log_p, rollout.options);
    posterior_optimizer->zero_grad();
    loss.backward();
    posterior_optimizer->step();
    p.posterior_loss = loss.item<double>();
  }
  p.time_posterior += since(start);
  return bonus;
}

void Trainer::State::behaviour_cloning(int epochs,
                                       torch::optim::Adam& optimizer,
                                       const std::string& e_step, bool fit_std,
                                       TrainerProgress& p) {
  const torch::Tensor normalized = policy->normalize(demo_observations);
  const torch::Tensor labels = demo_options(normalized, e_step, p);
  const torch::Tensor prev =
      previous_options(labels, demo_segments, policy->initial_option());
  const auto start = Clock::now();
  const int64_t rows = normalized.size(0);
  policy->train();
  double loss_sum = 0;
  int batches = 0;
  for (int epoch = 0; epoch < epochs; ++epoch) {
    const torch::Tensor order = torch::randperm(rows, generator, torch::kLong);
    for (int64_t first = 0; first < rows; first += config.bc_minibatch) {
      const torch::Tensor idx = order.narrow(
          0, first, std::min<int64_t>(config.bc_minibatch, rows - first));
      const torch::Tensor obs = normalized.index_select(0, idx);
      const torch::Tensor option = labels.index_select(0, idx);
      const torch::Tensor action = demo_actions.index_select(0, idx);
      const PolicyEvaluation ev = hairl::evaluate(
          *policy, obs, prev.index_select(0, idx), option, action);
      torch::Tensor log_prob_low = ev.log_prob_low;
      if (!fit_std) {
        GaussianParams gaussian = policy->action_distribution(obs, option);
        gaussian.log_std = gaussian.log_std.detach();
        log_prob_low = gaussian_log_prob(gaussian, action);
      }
      const torch::Tensor loss = -(ev.log_prob_high + log_prob_low).mean();
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      if (epoch + 1 == epochs) {
        loss_sum += loss.item<double>();
        ++batches;
      }
    }
  }
  policy->eval();
  p.bc_loss = loss_sum / std::max(1, batches);
  p.time_ppo += since(start);
}

TrainerProgress Trainer::iterate() {
  State& s = *s_;
  if (done()) throw std::logic_error("the run has finished its iterations");
  const auto start = Clock::now();
  TrainerProgress p;
  p.iterations = s.config.iterations;
  p.demo_return = s.demo_return;
  const double progress =
      static_cast<double>(s.iteration) / s.config.iterations;
  const PpoConfig& ppo = s.config.ppo;
  s.policy->set_log_std_max(s.config.policy.log_std_max -
                            s.config.log_std_max_drop * progress);
  if (s.algo.imitation == "bc") {
    // The first rounds label by the nearest option mean (see estep.h).
    s.behaviour_cloning(
        s.config.bc_epochs, *s.bc_optimizer,
        s.iteration < kNearestMeanRounds ? "nearest_mean" : s.config.e_step,
        true, p);
  } else {
    auto phase = Clock::now();
    const Rollout rollout = s.collector->collect(
        *s.policy, ppo.steps, ppo.normalize_observations, ppo.clip_actions,
        s.config.argmax_option_envs, s.generator);
    p.time_rollout = since(phase);
    s.env_steps += static_cast<uint64_t>(rollout.steps) * rollout.envs;
    if (!rollout.episode_returns.empty()) {
      p.train_return = std::accumulate(rollout.episode_returns.begin(),
                                       rollout.episode_returns.end(), 0.0) /
                       rollout.episode_returns.size();
    }
    if (s.iteration % s.config.discriminator_every == 0) {
      const torch::Tensor normalized = s.policy->normalize(s.demo_observations);
      const torch::Tensor labels =
          s.demo_options(normalized, s.config.e_step, p);
      phase = Clock::now();
      s.train_discriminator(rollout, normalized, labels, p);
      p.time_discriminator = since(phase);
    }
    torch::Tensor rewards = s.config.il_weight * s.imitation_rewards(rollout);
    p.imitation_reward = rewards.mean().item<double>();
    if (s.config.absorbing && s.algo.imitation != "bc") {
      torch::NoGradGuard no_grad;
      p.absorbing_reward =
          s.reward_of(s.discriminator->absorbing()).item<double>();
    }
    if (s.trains_posterior()) {
      const torch::Tensor bonus = s.train_posterior(rollout, p);
      if (s.algo.directed_info) rewards = rewards + s.config.di_weight * bonus;
    }
    phase = Clock::now();
    if (ppo.normalize_rewards) {
      rewards = s.scaler->scale(
          rewards, rollout.terminated.logical_or(rollout.truncated),
          rollout.steps);
    }
    p.ppo = s.ppo->update(rollout, rewards, progress, s.generator);
    p.time_ppo = since(phase);
    if (s.config.bc_interleave_epochs > 0) {
      // Means only: AIRL's -log pi reward sets the std.
      s.behaviour_cloning(s.config.bc_interleave_epochs, *s.bc_optimizer,
                          s.config.e_step, false, p);
    }
  }
  s.check_finite();
  ++s.iteration;
  p.iteration = s.iteration;
  p.env_steps = s.env_steps;
  if (s.iteration % s.config.eval_every == 0 || done()) {
    const auto phase = Clock::now();
    const EpisodeStats eval =
        evaluate_policy(*s.policy, s.model, s.task, s.config.eval_episodes,
                        derive_seed(s.config.seed, kSelectionSeedStream),
                        ActMode::kDeterministic);
    p.time_evaluation = since(phase);
    p.evaluated = true;
    p.eval_return = eval.mean();
    p.eval_std = eval.std();
    if (s.task->has_goal()) p.eval_success_rate = eval.success_rate();
    if (p.eval_return > s.best_return) {
      s.best_return = p.eval_return;
      save_policy(s.files.best, s.config.task, *s.policy, s.env_steps);
    }
  }
  p.best_return = s.best_return;
  s.seconds += since(start);
  p.seconds = s.seconds;
  p.steps_per_second = s.env_steps / std::max(1e-9, s.seconds);
  s.log->row(progress_row(p));
  if (s.iteration % s.config.checkpoint_every == 0 || done()) checkpoint();
  return p;
}

void Trainer::checkpoint() {
  State& s = *s_;
  s.save_state();
  save_policy(s.files.policy, s.config.task, *s.policy, s.env_steps);
  std::string error;
  plot_learning_curve(s.files.metrics, s.files.curve,
                      s.config.algo + " on " + s.config.task + ", seed " +
                          std::to_string(s.config.seed),
                      s.demo_return, &error);
}

void Trainer::State::check_finite() const {
  const auto check = [this](const char* network,
                            const std::vector<torch::Tensor>& parameters) {
    for (const torch::Tensor& t : parameters) {
      if (!torch::isfinite(t).all().item<bool>()) {
        throw std::runtime_error(
            "iteration " + std::to_string(iteration + 1) + " left the " +
            network +
            " with non-finite parameters (training diverged); state.pt keeps "
            "the last checkpoint, from before it");
      }
    }
  };
  check("policy", policy->parameters());
  if (discriminator) check("discriminator", discriminator->parameters());
  if (posterior) check("posterior", posterior->parameters());
}

void Trainer::State::save_state() const {
  torch::serialize::OutputArchive archive;
  archive.write("config", c10::IValue(trainer_config_to_yaml(config)));
  archive.write("counters", torch::tensor({static_cast<int64_t>(iteration),
                                           static_cast<int64_t>(env_steps)}));
  // from_blob, not torch::tensor: that would round doubles to float.
  double figures[] = {seconds, best_return, demo_return};
  archive.write("figures",
                torch::from_blob(figures, {3}, torch::kDouble).clone());
  archive.write("torch_rng", generator.get_state());
  torch::serialize::OutputArchive nets;
  policy->save(nets);
  archive.write("policy", nets);
  torch::serialize::OutputArchive optimizers;
  ppo->save(optimizers);
  archive.write("ppo", optimizers);
  torch::serialize::OutputArchive collector_state;
  collector->save(collector_state);
  archive.write("collector", collector_state);
  torch::serialize::OutputArchive scaler_state;
  scaler->save(scaler_state);
  archive.write("reward_scaler", scaler_state);
  auto save_module = [&archive](const char* name,
                                const torch::nn::Module& module,
                                const torch::optim::Optimizer* optimizer) {
    torch::serialize::OutputArchive m;
    module.save(m);
    archive.write(name, m);
    save_optimizer(archive, std::string(name) + "_optimizer", *optimizer);
  };
  if (discriminator) {
    save_module("discriminator", *discriminator, discriminator_optimizer.get());
  }
  if (posterior)
    save_module("posterior", *posterior, posterior_optimizer.get());
  if (bc_optimizer) save_optimizer(archive, "bc_optimizer", *bc_optimizer);
  archive.write("demo_observations", demo_observations);
  archive.write("demo_actions", demo_actions);
  archive.write("demo_labels", demo_labels.defined()
                                   ? demo_labels
                                   : torch::empty({0}, torch::kLong));
  archive.write("demo_true_labels", demo_true_labels.defined()
                                        ? demo_true_labels
                                        : torch::empty({0}, torch::kLong));
  archive.write("demo_starts", torch::tensor(demo_segments.starts));
  archive.write("demo_lengths", torch::tensor(demo_segments.lengths));
  archive.write("demo_terminations", torch::tensor(demo_terminations));
  std::ostringstream payload;
  archive.save_to(payload);
  write_checked_file(files.state, kStateKind, kStateVersion, payload.str());
}

void Trainer::State::load_state(torch::serialize::InputArchive& archive) {
  torch::Tensor counters, figures, rng;
  archive.read("counters", counters);
  archive.read("figures", figures);
  archive.read("torch_rng", rng);
  iteration = static_cast<int>(counters[0].item<int64_t>());
  env_steps = static_cast<uint64_t>(counters[1].item<int64_t>());
  seconds = figures[0].item<double>();
  best_return = figures[1].item<double>();
  demo_return = figures[2].item<double>();
  torch::serialize::InputArchive nets;
  archive.read("policy", nets);
  policy->load(nets);
  policy->eval();
  torch::serialize::InputArchive optimizers;
  archive.read("ppo", optimizers);
  ppo->load(optimizers);
  torch::serialize::InputArchive collector_state;
  archive.read("collector", collector_state);
  collector->load(collector_state);
  torch::serialize::InputArchive scaler_state;
  archive.read("reward_scaler", scaler_state);
  scaler->load(scaler_state);
  auto load_module = [&archive](const char* name, torch::nn::Module& module,
                                torch::optim::Optimizer* optimizer) {
    torch::serialize::InputArchive m;
    archive.read(name, m);
    module.load(m);
    load_optimizer(archive, std::string(name) + "_optimizer", *optimizer);
  };
  if (discriminator) {
    load_module("discriminator", *discriminator, discriminator_optimizer.get());
    discriminator->eval();
  }
  if (posterior)
    load_module("posterior", *posterior, posterior_optimizer.get());
  if (bc_optimizer) load_optimizer(archive, "bc_optimizer", *bc_optimizer);
  torch::Tensor labels, starts, lengths;
  archive.read("demo_observations", demo_observations);
  archive.read("demo_actions", demo_actions);
  archive.read("demo_labels", labels);
  archive.read("demo_starts", starts);
  archive.read("demo_lengths", lengths);
  torch::Tensor terminations;
  archive.read("demo_terminations", terminations);
  demo_terminations = terminations.item<int64_t>();
  if (labels.numel() > 0) demo_labels = labels;
  torch::Tensor true_labels;
  if (archive.try_read("demo_true_labels", true_labels) &&
      true_labels.numel() > 0) {
    demo_true_labels = true_labels;
  }
  demo_segments = Segments();
  for (int64_t i = 0; i < starts.numel(); ++i) {
    demo_segments.starts.push_back(starts[i].item<int64_t>());
    demo_segments.lengths.push_back(lengths[i].item<int64_t>());
  }
  generator.set_state(rng);
}

void run_training(Trainer& trainer, const std::atomic<bool>& stop,
                  const std::function<void(const TrainerProgress&)>& progress) {
  while (!trainer.done()) {
    if (stop) {
      trainer.checkpoint();
      return;
    }
    const TrainerProgress p = trainer.iterate();
    if (progress) progress(p);
  }
}

}  // namespace hairl
