#include "hairl/rl/ppo.h"

#include <torch/torch.h>

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "hairl/core/thread_pool.h"
#include "hairl/nn/optimizer_state.h"
#include "hairl/rl/gae.h"

namespace hairl {

void PpoConfig::validate() const {
  auto require = [](bool ok, const std::string& message) {
    if (!ok) throw std::invalid_argument("ppo config: " + message);
  };
  require(envs >= 1 && steps >= 1, "envs and steps must be positive");
  require(slice_envs >= 1, "slice_envs must be positive");
  require(epochs >= 1 && minibatch >= 1,
          "epochs and minibatch must be positive");
  require(gamma > 0 && gamma <= 1, "gamma must be in (0, 1]");
  require(lambda >= 0 && lambda <= 1, "lambda must be in [0, 1]");
  require(clip > 0, "clip must be positive");
  require(lr_high > 0 && lr_low > 0 && lr_critic > 0,
          "learning rates must be positive");
  require(max_grad_norm > 0, "max_grad_norm must be positive");
  require(value_clip >= 0 && target_kl >= 0 && entropy_high >= 0 &&
              entropy_low >= 0,
          "value_clip, target_kl and entropy weights must be >= 0");
}

const EnumNames<LrSchedule>& enum_names(LrSchedule) {
  static const EnumNames<LrSchedule> names = {
      {LrSchedule::kLinear, "linear"}, {LrSchedule::kConstant, "constant"}};
  return names;
}

struct Ppo::Optimizers {
  std::unique_ptr<torch::optim::Adam> high, low, critic;
  std::vector<torch::Tensor> high_params, low_params, critic_params;
};

namespace {
std::unique_ptr<torch::optim::Adam> make_adam(
    const std::vector<torch::Tensor>& params, double lr, double eps) {
  if (params.empty()) return nullptr;
  return std::make_unique<torch::optim::Adam>(
      params, torch::optim::AdamOptions(lr).eps(eps));
}

void set_lr(torch::optim::Adam* optimizer, double lr) {
  if (!optimizer) return;
  for (auto& group : optimizer->param_groups()) {
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
  }
}

torch::Tensor clipped_surrogate(const torch::Tensor& log_prob,
                                const torch::Tensor& old_log_prob,
                                const torch::Tensor& advantages, double clip) {
  const torch::Tensor ratio = (log_prob - old_log_prob).exp();
  return -torch::min(ratio * advantages,
                     ratio.clamp(1.0 - clip, 1.0 + clip) * advantages)
              .mean();
}

torch::Tensor normalized(const torch::Tensor& x) {
  return (x - x.mean()) / (x.std() + 1e-8);
}

// Where the two levels' minibatch steps touch: the low level's forward pass
// reads the high level's option context (detached, as its input), so its
// pass k comes after the high level's step k - 1 and before its step k, as
// in one serial update. A level that fails stops the other's waits.
class LevelOrder {
 public:
  // Each returns false once the other level has failed.
  bool wait_for_high_steps(int count) {
    return wait([&] { return high_steps_ >= count; });
  }
  bool wait_for_low_reads(int count) {
    return wait([&] { return low_reads_ >= count; });
  }
  void high_stepped() {
    change([&] { ++high_steps_; });
  }
  void low_read() {
    change([&] { ++low_reads_; });
  }
  void fail() {
    change([&] { failed_ = true; });
  }

 private:
  template <class Ready>
  bool wait(Ready ready) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return failed_ || ready(); });
    return !failed_;
  }
  template <class Change>
  void change(Change change) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      change();
    }
    changed_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  int high_steps_ = 0, low_reads_ = 0;
  bool failed_ = false;
};
}  // namespace

Ppo::Ppo(Policy policy, PpoConfig config, int threads)
    : policy_(std::move(policy)),
      config_(std::move(config)),
      optimizers_(std::make_unique<Optimizers>()) {
  config_.validate();
  optimizers_->high_params = policy_->high_level_parameters();
  optimizers_->low_params = policy_->low_level_parameters();
  optimizers_->critic_params = policy_->critic_parameters();
  optimizers_->high =
      make_adam(optimizers_->high_params, config_.lr_high, config_.adam_eps);
  optimizers_->low =
      make_adam(optimizers_->low_params, config_.lr_low, config_.adam_eps);
  optimizers_->critic = make_adam(optimizers_->critic_params, config_.lr_critic,
                                  config_.adam_eps);
  // A second thread only for a high level to update beside the low one.
  threads_ = std::make_unique<ThreadPool>(
      optimizers_->high ? std::min(threads, 2) : 1);
}

Ppo::~Ppo() = default;

PpoStats Ppo::update(const Rollout& rollout, const torch::Tensor& rewards,
                     double progress, c10::optional<at::Generator> generator) {
  const double scale = config_.lr_schedule == LrSchedule::kLinear
                           ? std::max(0.0, 1.0 - progress)
                           : 1.0;
  set_lr(optimizers_->high.get(), config_.lr_high * scale);
  set_lr(optimizers_->low.get(), config_.lr_low * scale);
  set_lr(optimizers_->critic.get(), config_.lr_critic * scale);

  // A truncated episode's last state keeps its value: r + gamma V(s_final).
  const torch::Tensor learning_rewards =
      rewards + config_.gamma * rollout.truncation_value;
  const torch::Tensor episode_end =
      rollout.terminated.logical_or(rollout.truncated);
  const Advantages high = compute_gae(
      learning_rewards, rollout.value_high, episode_end, rollout.last_value,
      rollout.steps, rollout.envs, config_.gamma, config_.lambda);
  const Advantages low = compute_gae(
      learning_rewards, rollout.value_low, episode_end, rollout.last_value,
      rollout.steps, rollout.envs, config_.gamma, config_.lambda);
  const double returns_std = low.returns.std().item<double>();
  const bool has_high_level = optimizers_->high != nullptr;
  // Argmax options (Collector's argmax_option_envs) are not the high level's
  // draws: its update leaves those rows out.
  const bool every_option_sampled = rollout.options_sampled.all().item<bool>();

  // Each level's minibatch step adds to its own fields of `stats` (summed
  // over all minibatches in order) and its loss and gradient involve no
  // parameter of the other's. pi_theta's:
  PpoStats stats;
  auto step_high = [&](const torch::Tensor& idx, int k, LevelOrder& order) {
    const PolicyEvaluation ev =
        evaluate_high_level(*policy_, rollout.observations.index_select(0, idx),
                            rollout.prev_options.index_select(0, idx),
                            rollout.options.index_select(0, idx));
    torch::Tensor rows = idx, log_prob_high = ev.log_prob_high,
                  entropy_high = ev.entropy_high;
    if (!every_option_sampled) {
      const torch::Tensor keep =
          rollout.options_sampled.index_select(0, idx).nonzero().squeeze(-1);
      rows = idx.index_select(0, keep);
      log_prob_high = log_prob_high.index_select(0, keep);
      entropy_high = entropy_high.index_select(0, keep);
    }
    torch::Tensor loss_high = torch::zeros({});
    if (rows.numel() > 1) {  // normalized() needs two
      loss_high =
          clipped_surrogate(
              log_prob_high, rollout.log_prob_high.index_select(0, rows),
              normalized(high.advantages.index_select(0, rows)), config_.clip) -
          config_.entropy_high * entropy_high.mean();
    }
    optimizers_->high->zero_grad();
    if (loss_high.requires_grad()) loss_high.backward();
    torch::nn::utils::clip_grad_norm_(optimizers_->high_params,
                                      config_.max_grad_norm);
    if (!order.wait_for_low_reads(k + 1)) return false;
    optimizers_->high->step();
    order.high_stepped();
    torch::NoGradGuard no_grad;
    stats.loss_high += loss_high.item<double>();
    stats.entropy_high += ev.entropy_high.mean().item<double>();
    return true;
  };

  // pi_phi's and Q's, which also sums the epoch's KL.
  auto step_low = [&](const torch::Tensor& idx, int k, LevelOrder& order,
                      double& epoch_kl) {
    if (has_high_level && !order.wait_for_high_steps(k)) return false;
    const PolicyEvaluation ev =
        evaluate_low_level(*policy_, rollout.observations.index_select(0, idx),
                           rollout.options.index_select(0, idx),
                           rollout.actions.index_select(0, idx));
    order.low_read();
    const torch::Tensor old_low = rollout.log_prob_low.index_select(0, idx);
    const torch::Tensor loss_low =
        clipped_surrogate(ev.log_prob_low, old_low,
                          normalized(low.advantages.index_select(0, idx)),
                          config_.clip) -
        config_.entropy_low * ev.entropy_low.mean();
    const torch::Tensor q =
        ev.option_values
            .gather(-1, rollout.options.index_select(0, idx).unsqueeze(-1))
            .squeeze(-1);
    const torch::Tensor target = low.returns.index_select(0, idx);
    torch::Tensor loss_value = (q - target).pow(2);
    if (config_.value_clip > 0) {
      const torch::Tensor old_q = rollout.value_low.index_select(0, idx);
      const double limit = config_.value_clip * returns_std;
      const torch::Tensor clipped_q = old_q + (q - old_q).clamp(-limit, limit);
      loss_value = torch::max(loss_value, (clipped_q - target).pow(2));
    }
    loss_value = loss_value.mean();

    optimizers_->low->zero_grad();
    optimizers_->critic->zero_grad();
    (loss_low + loss_value).backward();
    torch::nn::utils::clip_grad_norm_(optimizers_->low_params,
                                      config_.max_grad_norm);
    optimizers_->low->step();
    torch::nn::utils::clip_grad_norm_(optimizers_->critic_params,
                                      config_.max_grad_norm);
    optimizers_->critic->step();

    torch::NoGradGuard no_grad;
    const torch::Tensor log_ratio = ev.log_prob_low - old_low;
    // The low-energy KL estimator (ratio - 1) - log ratio.
    const double kl = ((log_ratio.exp() - 1) - log_ratio).mean().item<double>();
    epoch_kl += kl;
    stats.approx_kl += kl;
    stats.clip_fraction += ((log_ratio.exp() - 1).abs() > config_.clip)
                               .to(torch::kFloat)
                               .mean()
                               .item<double>();
    stats.loss_low += loss_low.item<double>();
    stats.loss_value += loss_value.item<double>();
    stats.entropy_low += ev.entropy_low.mean().item<double>();
    return true;
  };

  int minibatches = 0;
  const int64_t total = rollout.observations.size(0);
  policy_->train();
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    const torch::Tensor shuffled =
        torch::randperm(total, generator, torch::kLong);
    std::vector<torch::Tensor> batches;
    for (int64_t start = 0; start < total; start += config_.minibatch) {
      batches.push_back(shuffled.narrow(
          0, start, std::min<int64_t>(config_.minibatch, total - start)));
    }
    // With two threads the levels' epochs run side by side, each in its
    // serial order and in LevelOrder where they touch: the same bits as one
    // thread's interleaved steps, and as one backward pass of the summed
    // losses (no loss term involves the other level's parameters).
    double epoch_kl = 0;
    LevelOrder order;
    const int count = static_cast<int>(batches.size());
    if (has_high_level && threads_->threads() >= 2) {
      threads_->parallel_for(2, [&](int level) {
        try {
          for (int k = 0; k < count; ++k) {
            const bool go = level == 0
                                ? step_low(batches[k], k, order, epoch_kl)
                                : step_high(batches[k], k, order);
            if (!go) return;
          }
        } catch (...) {
          order.fail();
          throw;
        }
      });
    } else {
      for (int k = 0; k < count; ++k) {
        step_low(batches[k], k, order, epoch_kl);
        if (has_high_level) step_high(batches[k], k, order);
      }
    }
    minibatches += static_cast<int>(batches.size());
    stats.epochs_run = epoch + 1;
    if (config_.target_kl > 0 && epoch_kl / batches.size() > config_.target_kl)
      break;
  }
  policy_->eval();
  for (double* s : {&stats.loss_high, &stats.loss_low, &stats.loss_value,
                    &stats.entropy_high, &stats.entropy_low, &stats.approx_kl,
                    &stats.clip_fraction}) {
    *s /= std::max(1, minibatches);
  }
  const double var_returns = low.returns.var().item<double>();
  stats.explained_variance =
      var_returns > 0
          ? 1.0 - (low.returns - rollout.value_low).var().item<double>() /
                      var_returns
          : 0.0;
  return stats;
}

void Ppo::save(torch::serialize::OutputArchive& archive) const {
  for (const auto& [name, optimizer] :
       {std::pair{"high", optimizers_->high.get()},
        std::pair{"low", optimizers_->low.get()},
        std::pair{"critic", optimizers_->critic.get()}}) {
    if (optimizer)
      save_optimizer(archive, std::string("optimizer_") + name, *optimizer);
  }
}

void Ppo::load(torch::serialize::InputArchive& archive) {
  for (const auto& [name, optimizer] :
       {std::pair{"high", optimizers_->high.get()},
        std::pair{"low", optimizers_->low.get()},
        std::pair{"critic", optimizers_->critic.get()}}) {
    if (optimizer)
      load_optimizer(archive, std::string("optimizer_") + name, *optimizer);
  }
}

}  // namespace hairl
