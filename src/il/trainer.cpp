#include "hairl/il/trainer.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "hairl/core/random.h"
#include "hairl/core/stopwatch.h"
#include "hairl/core/text.h"
#include "hairl/il/estep.h"
#include "hairl/il/label_agreement.h"
#include "hairl/io/checked_file.h"
#include "hairl/io/checkpoint.h"
#include "hairl/io/reward_checkpoint.h"
#include "hairl/nn/threads.h"
#include "hairl/rl/reward_scaler.h"
#include "hairl/rl/segments.h"
#include "hairl/sim/task.h"
#include "trainer_state.h"

namespace hairl {

namespace {
// Hard-EM rounds that label by the nearest option mean (see estep.h).
constexpr int kNearestMeanRounds = 10;

std::vector<int64_t> as_vector(const torch::Tensor& labels) {
  const torch::Tensor flat = labels.to(torch::kLong).contiguous();
  return {flat.data_ptr<int64_t>(), flat.data_ptr<int64_t>() + flat.numel()};
}

DemoLabeling labeling_of(EStep e_step) {
  return e_step == EStep::kPosterior ? DemoLabeling::kPosterior
                                     : DemoLabeling::kViterbi;
}

}  // namespace

RunFiles::RunFiles(std::string dir)
    : folder(std::move(dir)),
      state(folder + "/state.pt"),
      policy(folder + "/policy.pt"),
      reward(folder + "/reward.pt"),
      best(folder + "/best.pt"),
      metrics(folder + "/metrics.csv"),
      curve(folder + "/curve.png"),
      config(folder + "/config.yaml"),
      result(folder + "/result.yaml") {}

void Trainer::State::set_given_reward(std::string bytes,
                                      const std::string& name) {
  RewardCheckpoint checkpoint = reward_from_checkpoint_bytes(bytes, name);
  if (config.reward_potential && !checkpoint.discriminator->config().shaped) {
    throw CheckpointError(
        "reward '" + name +
        "' has no potential h (its run's discriminator.shaped was false); "
        "reward_potential needs a shaped reward, as config/hairl_shaped.yaml "
        "learns: set it false to pay this reward's f");
  }
  auto learned = std::make_unique<LearnedReward>(std::move(checkpoint),
                                                 config.reward_potential);
  learned->check_compatible(
      name, config.task, run->collector->observation_size(),
      run->collector->action_size(), algo.hierarchical, options());
  given_reward = std::move(learned);
  given_reward_bytes = std::move(bytes);
}

void Trainer::State::build() {
  algo = algorithm(config.algo);
  config.policy.kind =
      algo.hierarchical ? PolicyKind::kOption : PolicyKind::kFlat;
  const int threads = config.threads.resolve();
  set_compute_threads(1);  // updates on one thread: see nn/threads.h
  torch::manual_seed(config.seed);
  PpoConfig ppo_config = config.ppo;
  if (algo.directed_info) ppo_config.entropy_high += config.di_entropy;
  run = std::make_unique<PpoRun>(config.task, model_dir, config.seed, threads,
                                 config.policy, ppo_config);
  update_threads = std::make_unique<ThreadPool>(std::min(threads, 2));
  policy()->eval();
  if (algo.imitation == Imitation::kBc ||
      (algo.imitation != Imitation::kNone && config.bc_interleave_epochs > 0)) {
    cloning = std::make_unique<BehaviourCloning>(policy(), config.bc_lr,
                                                 config.bc_minibatch);
  }
  limits = std::make_unique<ControlLimits>(*run->model);
  if (algo.imitation == Imitation::kAirl ||
      algo.imitation == Imitation::kGail) {
    reward = AdversarialReward::make(algo.imitation, config, policy(), *limits);
  }
  if (trains_posterior()) {
    posterior = Posterior(run->collector->observation_size(), options(),
                          config.posterior);
    posterior_optimizer = std::make_unique<torch::optim::Adam>(
        posterior->parameters(),
        torch::optim::AdamOptions(config.posterior_lr));
  }
  generator = at::detail::getDefaultCPUGenerator().clone();
  evaluation = std::make_unique<PeriodicEvaluation>(
      *run, config.seed, config.eval_every, config.eval_episodes, files.best);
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
  const Collector& collector = *s.run->collector;
  if (s.algo.imitation == Imitation::kNone) {
    // Not validate()'s: a config file may leave the reward to the command
    // line (config/reward_ppo.yaml).
    if (config.reward.empty()) {
      throw std::invalid_argument(
          "algo " + config.algo +
          " trains on a learned reward: set reward (hairl_train --reward, "
          "train.launch reward:=) to a run's reward.pt");
    }
    s.set_given_reward(read_checkpoint_file(config.reward, "reward"),
                       config.reward);
  }
  if (!demos.episodes.empty() &&
      (!same_base_task(demos.task, config.task) ||
       demos.observation_size != collector.observation_size() ||
       demos.action_size != collector.action_size())) {
    throw std::invalid_argument(
        "the demonstrations are of " +
        task_with_sizes(demos.task, demos.observation_size, demos.action_size) +
        "; the run trains " +
        task_with_sizes(config.task, collector.observation_size(),
                        collector.action_size()));
  }
  if (s.algo.imitation == Imitation::kNone) {
    if (!demos.episodes.empty()) {
      throw std::invalid_argument(
          "algo " + config.algo + " trains on the learned reward '" +
          config.reward + "', not on demonstrations: give none");
    }
    s.demos.observations =
        torch::empty({0, collector.observation_size()}, torch::kDouble);
    s.demos.actions = torch::empty({0, collector.action_size()});
  } else {
    s.demos = select_demos(demos, config.demo_steps,
                           derive_seed(config.seed, seed_stream::kDemos),
                           s.algo.hierarchical ? s.options() : 0,
                           config.demo_labels == DemoLabels::kCheck, *s.limits);
  }
  // Behaviour cloning starts from the demos' statistics (pure BC never
  // rolls out).
  if (s.algo.imitation == Imitation::kBc) {
    s.policy()->update_normalizer(s.demos.observations);
  }
  if (s.warm_start_due(0)) {
    TrainerProgress ignored;
    s.warm_start(ignored);
  }

  std::filesystem::create_directories(output_dir);
  std::filesystem::remove(s.files.metrics);  // a fresh run's own log
  s.record = std::make_unique<RunRecord>(s.files.metrics, s.files.curve,
                                         s.files.result, progress_columns());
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
  const std::string payload = read_checked_file(
      s->files.state, kTrainerStateKind, kTrainerStateVersion);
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
    throw CheckpointError("trainer state '" + s->files.state +
                          "' cannot be resumed: " + first_line(e.what()));
  }
  s->record = std::make_unique<RunRecord>(s->files.metrics, s->files.curve,
                                          s->files.result, progress_columns(),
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
  TrainerConfig changed = s_->config;
  changed.iterations = iterations;
  changed.validate();  // a warm start still to come must fit in the budget
  s_->config = changed;
  write_file_atomically(s_->files.config, trainer_config_to_yaml(s_->config));
}

void Trainer::set_slice_dispatcher(SliceDispatcher* dispatcher) {
  s_->run->collector->set_dispatcher(dispatcher);
}

const TrainerConfig& Trainer::config() const { return s_->config; }
const RunFiles& Trainer::files() const { return s_->files; }
int Trainer::iteration() const { return s_->iteration; }
Policy Trainer::policy() const { return s_->policy(); }

double Trainer::demo_return() const { return s_->demos.mean_return; }
double Trainer::best_return() const { return s_->evaluation->best_return(); }
size_t Trainer::demo_episodes() const { return s_->demos.episodes(); }
int64_t Trainer::demo_steps() const { return s_->demos.steps(); }

torch::Tensor Trainer::State::demo_options(const torch::Tensor& normalized,
                                           DemoLabeling labeling,
                                           TrainerProgress& p) {
  if (!algo.hierarchical) {
    return torch::zeros({normalized.size(0)}, torch::kLong);
  }
  if (demos.labels.defined()) return demos.labels;  // annotated: no E-step
  const auto start = Clock::now();
  torch::Tensor labels;
  switch (labeling) {
    case DemoLabeling::kNearestMean:
      labels = nearest_mean_options(*policy(), normalized, demos.actions);
      break;
    case DemoLabeling::kViterbi:
      labels =
          viterbi_options(*policy(), normalized, demos.actions, demos.segments);
      break;
    case DemoLabeling::kPosterior:
      labels = posterior->sample(normalized, demos.segments, generator);
      break;
  }
  p.time_e_step += seconds_since(start);
  if (demos.true_labels.defined()) {
    p.option_agreement = many_to_one_agreement(
        as_vector(labels), as_vector(demos.true_labels), options());
  }
  return labels;
}

void Trainer::State::clone_demos(BehaviourCloning& cloner, int epochs,
                                 DemoLabeling labeling, bool fit_std,
                                 TrainerProgress& p) {
  const torch::Tensor normalized = policy()->normalize(demos.observations);
  const torch::Tensor labels = demo_options(normalized, labeling, p);
  const torch::Tensor prev =
      previous_options(labels, demos.segments, policy()->initial_option());
  const auto start = Clock::now();
  p.bc_loss = cloner.fit(normalized, labels, prev, demos.actions, epochs,
                         fit_std, generator);
  p.time_ppo += seconds_since(start);
}

void Trainer::State::warm_start(TrainerProgress& p) {
  policy()->update_normalizer(demos.observations);
  BehaviourCloning cloner(policy(), config.bc_lr, config.bc_minibatch);
  // Viterbi labels (a warm start before the first rollout has no trained
  // posterior to sample), the first rounds k-means-like, so that the
  // options split.
  for (int e = 0; e < config.bc_pretrain_epochs; ++e) {
    clone_demos(cloner, 1,
                e < kNearestMeanRounds ? DemoLabeling::kNearestMean
                                       : DemoLabeling::kViterbi,
                config.bc_pretrain_fits_std, p);
  }
}

Trainer::State::PosteriorStep Trainer::State::posterior_step(
    const Rollout& rollout, TrainerProgress& p) {
  const auto start = Clock::now();
  auto segments = std::make_shared<const Segments>(rollout_segments(
      rollout.prev_options, rollout.steps, rollout.envs, options()));
  // The bonus is the posterior's view before this iteration's update (its
  // first pass), so the reward does not chase the step just taken.
  torch::Tensor first = posterior->log_probs(rollout.observations,
                                             rollout.prev_options, *segments);
  PosteriorStep step;
  step.bonus =
      first.detach().gather(-1, rollout.options.unsqueeze(-1)).squeeze(-1);
  p.time_posterior += seconds_since(start);
  step.update = [this, &rollout, &p, segments, first]() mutable {
    const auto start = Clock::now();
    for (int epoch = 0; epoch < config.posterior_epochs; ++epoch) {
      const torch::Tensor log_p =
          epoch == 0 ? first
                     : posterior->log_probs(rollout.observations,
                                            rollout.prev_options, *segments);
      const torch::Tensor loss = torch::nll_loss(log_p, rollout.options);
      posterior_optimizer->zero_grad();
      loss.backward();
      posterior_optimizer->step();
      p.posterior_loss = loss.item<double>();
    }
    first = torch::Tensor();  // its graph
    p.time_posterior += seconds_since(start);
  };
  return step;
}

TrainerProgress Trainer::iterate() {
  State& s = *s_;
  if (done()) throw std::logic_error("the run has finished its iterations");
  const auto start = Clock::now();
  TrainerProgress p;
  p.iterations = s.config.iterations;
  p.demo_return = s.demos.mean_return;
  const double progress =
      static_cast<double>(s.iteration) / s.config.iterations;
  const PpoConfig& ppo = s.config.ppo;
  Policy& policy = s.policy();
  policy->set_log_std_max(s.config.policy.log_std_max -
                          s.config.log_std_max_drop * progress);
  if (s.iteration > 0 && s.warm_start_due(s.iteration)) s.warm_start(p);
  if (s.algo.imitation == Imitation::kBc) {
    // Behaviour cloning; the first rounds label by the nearest option mean
    // (see estep.h).
    s.clone_demos(*s.cloning, s.config.bc_epochs,
                  s.iteration < kNearestMeanRounds
                      ? DemoLabeling::kNearestMean
                      : labeling_of(s.config.e_step),
                  true, p);
  } else {
    auto phase = Clock::now();
    const Rollout rollout = s.run->collector->collect(
        *policy, ppo.steps, ppo.normalize_observations, ppo.clip_actions,
        s.config.argmax_option_envs);
    p.time_rollout = seconds_since(phase);
    s.env_steps += static_cast<uint64_t>(rollout.steps) * rollout.envs;
    if (!rollout.episode_returns.empty()) {
      p.train_return = std::accumulate(rollout.episode_returns.begin(),
                                       rollout.episode_returns.end(), 0.0) /
                       rollout.episode_returns.size();
    }
    if (s.reward && s.iteration % s.config.discriminator_every == 0) {
      const torch::Tensor normalized = policy->normalize(s.demos.observations);
      const torch::Tensor labels =
          s.demo_options(normalized, labeling_of(s.config.e_step), p);
      phase = Clock::now();
      s.reward->train(rollout, s.demos, normalized, labels, s.generator, p);
      p.time_discriminator = seconds_since(phase);
    }
    torch::Tensor rewards;
    if (s.reward) {
      rewards = s.config.il_weight * s.reward->rewards(rollout);
      if (s.config.absorbing) {
        p.absorbing_reward = s.reward->absorbing_reward();
      }
    } else {
      rewards = s.given_reward->rewards(
          rollout, s.limits->clip(rollout.actions), ppo.gamma);
      if (s.given_reward->checkpoint().absorbing) {
        p.absorbing_reward = s.given_reward->absorbing_reward().item<double>();
      }
    }
    p.imitation_reward = rewards.mean().item<double>();
    std::function<void()> posterior_update;
    if (s.trains_posterior()) {
      State::PosteriorStep step = s.posterior_step(rollout, p);
      if (s.algo.directed_info) {
        rewards = rewards + s.config.di_weight * step.bonus;
      }
      posterior_update = std::move(step.update);
    }
    s.update_threads->parallel_for(posterior_update ? 2 : 1, [&](int task) {
      if (task == 1) return posterior_update();
      const auto phase = Clock::now();
      if (ppo.normalize_rewards) {
        rewards = s.run->scaler->scale(
            rewards, rollout.terminated.logical_or(rollout.truncated),
            rollout.steps);
      }
      p.ppo = s.run->ppo->update(rollout, rewards, progress, s.generator);
      p.time_ppo += seconds_since(phase);  // after a delayed warm start's
    });
    if (s.cloning) {
      // Means only: AIRL's -log pi reward sets the std.
      s.clone_demos(*s.cloning, s.config.bc_interleave_epochs,
                    labeling_of(s.config.e_step), false, p);
    }
  }
  s.check_finite();
  ++s.iteration;
  p.iteration = s.iteration;
  p.env_steps = s.env_steps;
  if (s.evaluation->due(s.iteration, done())) {
    const auto phase = Clock::now();
    const EpisodeStats eval = s.evaluation->evaluate(s.env_steps);
    p.time_evaluation = seconds_since(phase);
    p.evaluated = true;
    p.eval_return = eval.mean();
    p.eval_std = eval.std();
    if (s.run->task->has_goal()) p.eval_success_rate = eval.success_rate();
  }
  p.best_return = s.evaluation->best_return();
  s.seconds += seconds_since(start);
  p.seconds = s.seconds;
  p.steps_per_second = s.env_steps / std::max(1e-9, s.seconds);
  s.record->row(progress_row(p));
  if (s.iteration % s.config.checkpoint_every == 0 || done()) checkpoint();
  return p;
}

void Trainer::checkpoint() {
  State& s = *s_;
  s.save_state();
  save_policy(s.files.policy, s.config.task, *s.policy(), s.env_steps);
  if (s.reward) {
    save_reward(s.files.reward,
                s.reward->exported(s.config.task, s.config.algo, s.env_steps));
  }
  s.record->plot(s.config.algo + " on " + s.config.task + ", seed " +
                     std::to_string(s.config.seed),
                 s.demos.mean_return);
}

void run_training(Trainer& trainer, const std::atomic<bool>& stop,
                  const std::function<void(const TrainerProgress&)>& progress) {
  while (!trainer.done()) {
    if (stop) {
      trainer.checkpoint();
      return;
    }
    const int next = trainer.iteration() + 1;
    TrainerProgress p;
    try {
      p = trainer.iterate();
    } catch (const c10::Error& e) {
      // LibTorch's message goes on with a backtrace no user needs.
      throw std::runtime_error("iteration " + std::to_string(next) +
                               " failed in LibTorch: " + first_line(e.what()));
    }
    if (progress) progress(p);
  }
}

}  // namespace hairl
