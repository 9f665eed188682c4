#include "hairl/rl/collector.h"

#include <torch/torch.h>
#include <zlib.h>

#include <stdexcept>

namespace hairl {

namespace {
// mjData's buffer is mostly unused constraint space: zlib makes a
// checkpoint of 8 Hopper environments 27 MB smaller.
torch::Tensor compressed(const std::vector<unsigned char>& bytes) {
  uLongf size = compressBound(bytes.size());
  std::vector<unsigned char> out(size);
  if (compress2(out.data(), &size, bytes.data(), bytes.size(), 1) != Z_OK) {
    throw std::runtime_error("cannot compress an environment state");
  }
  return torch::from_blob(out.data(), {static_cast<int64_t>(size)},
                          torch::kUInt8)
      .clone();
}

std::vector<unsigned char> decompressed(const torch::Tensor& data,
                                        int64_t size) {
  const torch::Tensor in = data.contiguous();
  std::vector<unsigned char> out(size);
  uLongf out_size = size;
  if (in.scalar_type() != torch::kUInt8 ||
      uncompress(out.data(), &out_size, in.data_ptr<uint8_t>(), in.numel()) !=
          Z_OK ||
      static_cast<int64_t>(out_size) != size) {
    throw std::invalid_argument("collector state: an environment is damaged");
  }
  return out;
}

torch::Tensor to_tensor(const RowMatrix& m) {
  return torch::from_blob(const_cast<double*>(m.data()), {m.rows(), m.cols()},
                          torch::kDouble)
      .to(torch::kFloat);
}

// V(S, Z_prev) = sum_Z pi_theta(Z | S, Z_prev) Q(S, Z) without gradient.
torch::Tensor high_level_value(PolicyImpl& policy,
                               const torch::Tensor& normalized,
                               const torch::Tensor& prev_option) {
  torch::NoGradGuard no_grad;
  const EvalMode eval_mode(policy);
  const torch::Tensor probs =
      torch::softmax(policy.option_logits(normalized, prev_option), -1);
  return (probs * policy.option_values(normalized)).sum(-1);
}

// The first `argmax_rows` rows act by ActMode::kArgmaxOptions, the rest by
// kSampled.
PolicyAction act_split(PolicyImpl& policy, const torch::Tensor& normalized,
                       const torch::Tensor& prev_option, int argmax_rows,
                       c10::optional<at::Generator> generator) {
  const int64_t rows = normalized.size(0);
  const PolicyAction head = act(policy, normalized.narrow(0, 0, argmax_rows),
                                prev_option.narrow(0, 0, argmax_rows),
                                ActMode::kArgmaxOptions, -1, generator);
  if (argmax_rows == rows) return head;
  const PolicyAction tail =
      act(policy, normalized.narrow(0, argmax_rows, rows - argmax_rows),
          prev_option.narrow(0, argmax_rows, rows - argmax_rows),
          ActMode::kSampled, -1, generator);
  PolicyAction both;
  both.option = torch::cat({head.option, tail.option});
  both.action = torch::cat({head.action, tail.action});
  both.log_prob_high = torch::cat({head.log_prob_high, tail.log_prob_high});
  both.log_prob_low = torch::cat({head.log_prob_low, tail.log_prob_low});
  both.option_probs = torch::cat({head.option_probs, tail.option_probs});
  return both;
}
}  // namespace

ControlLimits::ControlLimits(const mjModel& model) {
  const ControlRange range = control_range(model);
  low_ = torch::from_blob(const_cast<double*>(range.low.data()),
                          {range.low.size()}, torch::kDouble)
             .to(torch::kFloat);
  high_ = torch::from_blob(const_cast<double*>(range.high.data()),
                           {range.high.size()}, torch::kDouble)
              .to(torch::kFloat);
}

torch::Tensor ControlLimits::clip(const torch::Tensor& actions) const {
  return torch::max(torch::min(actions, high_), low_);
}

Collector::Collector(ModelPtr model, std::shared_ptr<const Task> task, int envs,
                     uint64_t seed, int threads)
    : batch_(model, std::move(task), envs, seed, threads),
      limits_(*model),
      episode_return_(envs, 0.0),
      episode_length_(envs, 0) {
  batch_.reset();
}

Rollout Collector::collect(PolicyImpl& policy, int steps,
                           bool update_normalizer, bool clip_actions,
                           int argmax_option_envs,
                           c10::optional<at::Generator> generator) {
  torch::NoGradGuard no_grad;
  const int envs = batch_.size();
  if (argmax_option_envs < 0 || argmax_option_envs > envs) {
    throw std::invalid_argument(
        "argmax_option_envs is " + std::to_string(argmax_option_envs) +
        "; expected 0 to the " + std::to_string(envs) + " environments");
  }
  const torch::Tensor options_sampled =
      torch::arange(envs, torch::kLong) >= argmax_option_envs;
  const int n = policy.num_options();
  if (!prev_options_.defined() || prev_options_.size(0) != envs) {
    prev_options_ = torch::full({envs}, n, torch::kLong);
  }
  Rollout r;
  r.steps = steps;
  r.envs = envs;
  std::vector<torch::Tensor> obs, prev, opt, sampled, actions, lph, lpl, vh, vl,
      rew, term, trunc, tval;
  RowMatrix env_actions(envs, batch_.action_size());

  for (int t = 0; t < steps; ++t) {
    const torch::Tensor raw = to_tensor(batch_.observations());
    if (update_normalizer) policy.update_normalizer(raw);
    const torch::Tensor normalized = policy.normalize(raw);
    const PolicyAction a = argmax_option_envs == 0
                               ? act(policy, normalized, prev_options_,
                                     ActMode::kSampled, -1, generator)
                               : act_split(policy, normalized, prev_options_,
                                           argmax_option_envs, generator);
    const torch::Tensor q = policy.option_values(normalized);
    torch::Tensor sent = a.action;
    if (clip_actions) sent = limits_.clip(sent);
    const torch::Tensor sent_double = sent.to(torch::kDouble).contiguous();
    std::copy(sent_double.data_ptr<double>(),
              sent_double.data_ptr<double>() + sent_double.numel(),
              env_actions.data());
    const BatchStep& step = batch_.step(env_actions);

    obs.push_back(normalized);
    prev.push_back(prev_options_.clone());
    opt.push_back(a.option);
    sampled.push_back(options_sampled);
    actions.push_back(a.action);
    lph.push_back(a.log_prob_high);
    lpl.push_back(a.log_prob_low);
    vh.push_back((a.option_probs * q).sum(-1));
    vl.push_back(q.gather(-1, a.option.unsqueeze(-1)).squeeze(-1));

    torch::Tensor reward = torch::empty({envs});
    torch::Tensor terminated = torch::zeros({envs}, torch::kBool);
    torch::Tensor truncated = torch::zeros({envs}, torch::kBool);
    torch::Tensor truncation_value = torch::zeros({envs});
    std::vector<int64_t> truncated_rows;
    for (int b = 0; b < envs; ++b) {
      reward[b] = step.rewards[b];
      episode_return_[b] += step.rewards[b];
      ++episode_length_[b];
      if (step.terminated[b] || step.truncated[b]) {
        terminated[b] = static_cast<bool>(step.terminated[b]);
        truncated[b] = static_cast<bool>(step.truncated[b]);
        if (step.truncated[b]) truncated_rows.push_back(b);
        r.episode_returns.push_back(episode_return_[b]);
        r.episode_lengths.push_back(episode_length_[b]);
        episode_return_[b] = 0.0;
        episode_length_[b] = 0;
      }
    }
    if (!truncated_rows.empty()) {
      // The time limit cut these episodes: their last state still has a
      // value, which the advantage must see.
      const torch::Tensor rows = torch::tensor(truncated_rows, torch::kLong);
      const torch::Tensor final_obs = policy.normalize(
          to_tensor(step.final_observations).index_select(0, rows));
      truncation_value.index_put_(
          {rows},
          high_level_value(policy, final_obs, a.option.index_select(0, rows)));
    }
    rew.push_back(reward);
    term.push_back(terminated);
    trunc.push_back(truncated);
    tval.push_back(truncation_value);
    // A new episode starts with the dummy previous option.
    prev_options_ =
        torch::where(terminated.logical_or(truncated),
                     torch::full({envs}, n, torch::kLong), a.option);
  }
  r.observations = torch::cat(obs);
  r.prev_options = torch::cat(prev);
  r.options = torch::cat(opt);
  r.options_sampled = torch::cat(sampled);
  r.actions = torch::cat(actions);
  r.log_prob_high = torch::cat(lph);
  r.log_prob_low = torch::cat(lpl);
  r.value_high = torch::cat(vh);
  r.value_low = torch::cat(vl);
  r.env_rewards = torch::cat(rew);
  r.terminated = torch::cat(term);
  r.truncated = torch::cat(trunc);
  r.truncation_value = torch::cat(tval);
  r.last_value = high_level_value(
      policy, policy.normalize(to_tensor(batch_.observations())),
      prev_options_);
  return r;
}

void Collector::save(torch::serialize::OutputArchive& archive) const {
  const std::vector<EnvState> states = batch_.state();
  for (size_t i = 0; i < states.size(); ++i) {
    const EnvState& e = states[i];
    torch::serialize::OutputArchive env;
    env.write("rng", c10::IValue(e.rng));
    env.write("data", compressed(e.data));
    env.write("observation",
              torch::from_blob(const_cast<double*>(e.observation.data()),
                               {e.observation.size()}, torch::kDouble)
                  .clone());
    env.write("time", c10::IValue(e.time));
    env.write("counters",
              torch::tensor({static_cast<int64_t>(e.step),
                             static_cast<int64_t>(e.episode),
                             static_cast<int64_t>(e.total_steps),
                             static_cast<int64_t>(e.last.terminated),
                             static_cast<int64_t>(e.last.truncated),
                             static_cast<int64_t>(e.data.size())}));
    env.write("reward", c10::IValue(e.last.reward));
    archive.write("env" + std::to_string(i), env);
  }
  archive.write("prev_options", prev_options_.defined()
                                    ? prev_options_
                                    : torch::empty({0}, torch::kLong));
  // from_blob, not torch::tensor: that would round doubles to float.
  archive.write("episode_return",
                torch::from_blob(const_cast<double*>(episode_return_.data()),
                                 {static_cast<int64_t>(episode_return_.size())},
                                 torch::kDouble)
                    .clone());
  archive.write("episode_length",
                torch::tensor(std::vector<int64_t>(episode_length_.begin(),
                                                   episode_length_.end())));
}

void Collector::load(torch::serialize::InputArchive& archive) {
  std::vector<EnvState> states(batch_.size());
  for (size_t i = 0; i < states.size(); ++i) {
    EnvState& e = states[i];
    torch::serialize::InputArchive env;
    archive.read("env" + std::to_string(i), env);
    c10::IValue value;
    env.read("rng", value);
    e.rng = value.toStringRef();
    torch::Tensor data, observation, counters;
    env.read("data", data);
    env.read("observation", observation);
    env.read("counters", counters);
    observation = observation.to(torch::kDouble).contiguous();
    e.observation = Eigen::Map<const Eigen::VectorXd>(
        observation.data_ptr<double>(), observation.numel());
    env.read("time", value);
    e.time = value.toDouble();
    env.read("reward", value);
    e.last.reward = value.toDouble();
    if (counters.numel() != 6) {
      throw std::invalid_argument("collector state: malformed counters");
    }
    const auto c = counters.accessor<int64_t, 1>();
    e.step = static_cast<int>(c[0]);
    e.episode = static_cast<uint64_t>(c[1]);
    e.total_steps = static_cast<uint64_t>(c[2]);
    e.last.terminated = c[3] != 0;
    e.last.truncated = c[4] != 0;
    e.data = decompressed(data, c[5]);
  }
  torch::Tensor prev, returns, lengths;
  archive.read("prev_options", prev);
  archive.read("episode_return", returns);
  archive.read("episode_length", lengths);
  const int64_t envs = batch_.size();
  if ((prev.numel() != 0 && prev.numel() != envs) || returns.numel() != envs ||
      lengths.numel() != envs) {
    throw std::invalid_argument(
        "collector state is for another number of environments; expected " +
        std::to_string(envs));
  }
  batch_.set_state(states);
  prev_options_ = prev.numel() == 0 ? torch::Tensor() : prev.clone();
  returns = returns.to(torch::kDouble).contiguous();
  lengths = lengths.to(torch::kLong).contiguous();
  for (int64_t b = 0; b < envs; ++b) {
    episode_return_[b] = returns.data_ptr<double>()[b];
    episode_length_[b] = static_cast<int>(lengths.data_ptr<int64_t>()[b]);
  }
}

}  // namespace hairl
