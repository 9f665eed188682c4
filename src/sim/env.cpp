#include "hairl/sim/env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace hairl {

namespace {
// How often MuJoCo has reset this mjData for a bad state since its last
// mj_resetData (which zeroes the counts).
int simulation_resets(const mjData& data) {
  return data.warning[mjWARN_BADQPOS].number +
         data.warning[mjWARN_BADQVEL].number +
         data.warning[mjWARN_BADQACC].number;
}
}  // namespace

Env::Env(ModelPtr model, std::shared_ptr<const Task> task, uint64_t seed)
    : model_(std::move(model)), task_(std::move(task)), rng_(seed) {
  task_->check_model(*model_);
  data_ = mj_makeData(model_.get());
  if (data_ == nullptr) throw std::runtime_error("mj_makeData failed");
  dt_ = model_->opt.timestep * task_->frame_skip();
  observation_.setZero(task_->observation_size(*model_));
  // Until reset() there is no episode to step.
  last_.truncated = true;
}

Env::~Env() {
  if (data_ != nullptr) mj_deleteData(data_);
}

const Eigen::VectorXd& Env::reset(uint64_t seed) {
  rng_.reseed(seed);
  return reset();
}

const Eigen::VectorXd& Env::reset() {
  mj_resetData(model_.get(), data_);
  task_->randomize_initial_state(*model_, *data_, rng_);
  mj_forward(model_.get(), data_);
  if (task_->needs_contact_forces()) mj_rnePostConstraint(model_.get(), data_);
  task_->observe(*model_, *data_, observation_.data());
  step_ = 0;
  ++episode_;
  last_ = EnvStep();
  return observation_;
}

void Env::check_action(const Eigen::Ref<const Eigen::VectorXd>& action) const {
  if (action.size() != model_->nu) {
    std::string names;
    for (const auto& name : actuator_names(*model_)) {
      names += (names.empty() ? "" : ", ") + name;
    }
    throw std::invalid_argument("action has " + std::to_string(action.size()) +
                                " values; " + task_->name() + " expects " +
                                std::to_string(model_->nu) + " (" + names +
                                ")");
  }
  for (int i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i])) {
      throw std::invalid_argument("action[" + std::to_string(i) + "] is " +
                                  std::to_string(action[i]) +
                                  "; expected a finite number");
    }
  }
}

EnvStep Env::step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  check_action(action);
  if (last_.done()) {
    throw std::logic_error(
        episode_ == 0 ? "no episode started: reset first"
                      : std::string("episode ") + std::to_string(episode_) +
                            " has ended (" +
                            (last_.terminated ? "terminated" : "truncated") +
                            "): reset first");
  }
  const double before = task_->progress(*model_, *data_);
  const int resets_before = simulation_resets(*data_);
  // Written unclipped, as gym does: the actuators' ctrlrange clamps it.
  for (int i = 0; i < model_->nu; ++i) data_->ctrl[i] = action[i];
  for (int k = 0; k < task_->frame_skip(); ++k) mj_step(model_.get(), data_);
  if (task_->needs_contact_forces()) mj_rnePostConstraint(model_.get(), data_);

  StepOutcome outcome =
      task_->outcome(*model_, *data_, before, action.data(), dt_);
  // MuJoCo resets mjData by itself when the state blows up (a bad qpos,
  // qvel or qacc): the episode would go on from the model's initial state
  // with the task's userdata zeroed. It ends there instead.
  if (simulation_resets(*data_) != resets_before) outcome.terminated = true;
  task_->observe(*model_, *data_, observation_.data());
  ++step_;
  ++total_steps_;
  last_.reward = outcome.reward;
  last_.terminated = outcome.terminated;
  last_.success = outcome.success;
  last_.truncated = !outcome.terminated && step_ >= task_->horizon();
  return last_;
}

EnvState Env::state() const {
  EnvState state;
  state.rng = rng_.state();
  const auto* buffer = static_cast<const unsigned char*>(data_->buffer);
  state.data.assign(buffer, buffer + data_->nbuffer);
  state.time = data_->time;
  state.step = step_;
  state.episode = episode_;
  state.total_steps = total_steps_;
  state.last = last_;
  state.observation = observation_;
  return state;
}

void Env::check_state(const EnvState& state) const {
  if (state.data.size() != static_cast<size_t>(data_->nbuffer) ||
      state.observation.size() != observation_.size()) {
    throw std::invalid_argument(
        "environment state does not fit this " + task_->name() + " model (" +
        std::to_string(state.data.size()) + " bytes of data, " +
        std::to_string(state.observation.size()) + " observations; expected " +
        std::to_string(data_->nbuffer) + " and " +
        std::to_string(observation_.size()) + ")");
  }
  Rng().set_state(state.rng);  // throws for a malformed stream
}

void Env::set_state(const EnvState& state) {
  check_state(state);
  rng_.set_state(state.rng);
  std::copy(state.data.begin(), state.data.end(),
            static_cast<unsigned char*>(data_->buffer));
  data_->time = state.time;
  step_ = state.step;
  episode_ = state.episode;
  total_steps_ = state.total_steps;
  last_ = state.last;
  observation_ = state.observation;
}

}  // namespace hairl
