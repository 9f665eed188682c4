#include "hairl/rl/policy_runner.h"

#include <torch/torch.h>

#include <cmath>
#include <stdexcept>

#include "hairl/io/checkpoint.h"

namespace hairl {

struct PolicyRunner::Impl {
  PolicyCheckpoint checkpoint;
  std::string path;
  torch::Tensor prev_option;
  bool deterministic = true;
  int locked_option = -1;
  at::Generator generator;
};

PolicyRunner::PolicyRunner(const std::string& checkpoint_path, uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  impl_->checkpoint = load_policy(checkpoint_path);
  impl_->path = checkpoint_path;
  impl_->generator = at::detail::createCPUGenerator(seed);
  start_episode();
}

PolicyRunner::~PolicyRunner() = default;
PolicyRunner::PolicyRunner(PolicyRunner&&) noexcept = default;
PolicyRunner& PolicyRunner::operator=(PolicyRunner&&) noexcept = default;

void PolicyRunner::start_episode() {
  impl_->prev_option = torch::full(
      {1}, impl_->checkpoint.policy->initial_option(), torch::kLong);
}

Decision PolicyRunner::act(const Eigen::VectorXd& observation) {
  PolicyImpl& policy = *impl_->checkpoint.policy;
  if (observation.size() != policy.observation_size()) {
    throw std::invalid_argument(
        "observation has " + std::to_string(observation.size()) +
        " values; the policy (" + impl_->checkpoint.task + ") expects " +
        std::to_string(policy.observation_size()));
  }
  for (int i = 0; i < observation.size(); ++i) {
    if (!std::isfinite(observation[i])) {
      throw std::invalid_argument("observation[" + std::to_string(i) +
                                  "] is not finite");
    }
  }
  const torch::Tensor raw =
      torch::from_blob(const_cast<double*>(observation.data()),
                       {1, observation.size()}, torch::kDouble);
  // The runner's own random stream: deployment is reproducible from its
  // seed, whatever else in the process draws random numbers.
  const PolicyAction a = hairl::act(
      policy, policy.normalize(raw), impl_->prev_option,
      impl_->deterministic ? ActMode::kDeterministic : ActMode::kSampled,
      impl_->locked_option, impl_->generator);
  impl_->prev_option = a.option;
  Decision d;
  const torch::Tensor action = a.action.to(torch::kDouble).contiguous();
  d.action = Eigen::Map<const Eigen::VectorXd>(action.data_ptr<double>(),
                                               action.numel());
  d.option = static_cast<int>(a.option.item<int64_t>());
  const torch::Tensor probs = a.option_probs.to(torch::kDouble).contiguous();
  d.option_probs = Eigen::Map<const Eigen::VectorXd>(probs.data_ptr<double>(),
                                                     probs.numel());
  return d;
}

void PolicyRunner::set_deterministic(bool deterministic) {
  impl_->deterministic = deterministic;
}
bool PolicyRunner::deterministic() const { return impl_->deterministic; }

void PolicyRunner::lock_option(int option) {
  if (option < -1 || option >= num_options()) {
    throw std::out_of_range("option " + std::to_string(option) +
                            " is out of range; this policy has " +
                            std::to_string(num_options()) + " option(s): 0.." +
                            std::to_string(num_options() - 1) +
                            ", or -1 to release the lock");
  }
  impl_->locked_option = option;
}
int PolicyRunner::locked_option() const { return impl_->locked_option; }

const std::string& PolicyRunner::task() const { return impl_->checkpoint.task; }
const std::string& PolicyRunner::checkpoint_path() const { return impl_->path; }
int PolicyRunner::observation_size() const {
  return impl_->checkpoint.policy->observation_size();
}
int PolicyRunner::action_size() const {
  return impl_->checkpoint.policy->action_size();
}
int PolicyRunner::num_options() const {
  return impl_->checkpoint.policy->num_options();
}
uint64_t PolicyRunner::training_steps() const {
  return impl_->checkpoint.training_steps;
}

}  // namespace hairl
