#include "hairl/rl/rollout_slice.h"

#include <torch/torch.h>
#include <zlib.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "hairl/core/random.h"

namespace hairl {

namespace {
// The slices' random streams, apart from the environments' (derive_seed of
// the batch seed and an environment index).
constexpr uint64_t kSliceStreams = uint64_t{1} << 32;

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

// V(S, Z_prev) = sum_Z pi_theta(Z | S, Z_prev) Q(S, Z).
torch::Tensor high_level_value(PolicyImpl& policy,
                               const torch::Tensor& normalized,
                               const torch::Tensor& prev_option) {
  const torch::Tensor probs =
      torch::softmax(policy.option_logits(normalized, prev_option), -1);
  return (probs * policy.option_values(normalized)).sum(-1);
}

// The first `argmax_rows` rows act by ActMode::kArgmaxOptions, the rest by
// kSampled.
PolicyAction act_split(PolicyImpl& policy, const torch::Tensor& normalized,
                       const torch::Tensor& prev_option, int argmax_rows,
                       at::Generator& generator) {
  const int64_t rows = normalized.size(0);
  if (argmax_rows == 0) {
    return act(policy, normalized, prev_option, ActMode::kSampled, -1,
               generator);
  }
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

// (T*b, ...) time-major rows of every slice -> (T*B, ...) of the batch.
torch::Tensor interleave(const std::vector<torch::Tensor>& parts, int steps) {
  std::vector<torch::Tensor> shaped;
  for (const torch::Tensor& p : parts) {
    std::vector<int64_t> shape = p.sizes().vec();
    shape[0] /= steps;
    shape.insert(shape.begin(), steps);
    shaped.push_back(p.reshape(shape));
  }
  torch::Tensor all = torch::cat(shaped, 1);
  std::vector<int64_t> shape = all.sizes().vec();
  shape[1] *= shape[0];
  shape.erase(shape.begin());
  return all.reshape(shape);
}
}  // namespace

RolloutSlice::RolloutSlice(ModelPtr model, std::shared_ptr<const Task> task,
                           int first_env, int envs, uint64_t seed)
    : first_env_(first_env),
      batch_(model, std::move(task), envs, seed, 1, first_env),
      limits_(*model),
      generator_(at::make_generator<at::CPUGeneratorImpl>(
          derive_seed(seed, kSliceStreams + first_env))),
      episode_return_(envs, 0.0),
      episode_length_(envs, 0) {
  batch_.reset();
}

SliceRollout RolloutSlice::collect(PolicyImpl& policy, int steps,
                                   bool clip_actions, int argmax_envs) {
  torch::NoGradGuard no_grad;  // per thread
  const int envs = batch_.size();
  const int n = policy.num_options();
  if (!prev_options_.defined()) {
    prev_options_ = torch::full({envs}, n, torch::kLong);
  }
  const torch::Tensor options_sampled =
      torch::arange(envs, torch::kLong) >= argmax_envs;
  SliceRollout out;
  Rollout& r = out.rollout;
  r.steps = steps;
  r.envs = envs;
  std::vector<torch::Tensor> raws, obs, prev, opt, actions, lph, lpl, vh, vl;
  const size_t rows = static_cast<size_t>(steps) * envs;
  std::vector<float> rewards(rows), truncation_value(rows, 0.0f);
  std::vector<uint8_t> terminated(rows, 0), truncated(rows, 0);
  r.truncation_observations =
      torch::zeros({static_cast<int64_t>(rows), batch_.observation_size()});
  r.raw_truncation_observations = torch::zeros_like(r.truncation_observations);
  RowMatrix env_actions(envs, batch_.action_size());

  for (int t = 0; t < steps; ++t) {
    const torch::Tensor raw = to_tensor(batch_.observations());
    const torch::Tensor normalized = policy.normalize(raw);
    const PolicyAction a =
        act_split(policy, normalized, prev_options_, argmax_envs, generator_);
    const torch::Tensor q = policy.option_values(normalized);
    torch::Tensor sent = a.action;
    if (clip_actions) sent = limits_.clip(sent);
    const torch::Tensor sent_double = sent.to(torch::kDouble).contiguous();
    std::copy(sent_double.data_ptr<double>(),
              sent_double.data_ptr<double>() + sent_double.numel(),
              env_actions.data());
    const BatchStep& step = batch_.step(env_actions);

    raws.push_back(raw);
    obs.push_back(normalized);
    prev.push_back(prev_options_);
    opt.push_back(a.option);
    actions.push_back(a.action);
    lph.push_back(a.log_prob_high);
    lpl.push_back(a.log_prob_low);
    vh.push_back((a.option_probs * q).sum(-1));
    vl.push_back(q.gather(-1, a.option.unsqueeze(-1)).squeeze(-1));

    std::vector<int64_t> truncated_rows;
    std::vector<uint8_t> ended(envs, 0);
    for (int b = 0; b < envs; ++b) {
      const size_t row = static_cast<size_t>(t) * envs + b;
      rewards[row] = static_cast<float>(step.rewards[b]);
      episode_return_[b] += step.rewards[b];
      ++episode_length_[b];
      if (step.terminated[b] || step.truncated[b]) {
        terminated[row] = step.terminated[b];
        truncated[row] = step.truncated[b];
        ended[b] = 1;
        if (step.truncated[b]) truncated_rows.push_back(b);
        r.episode_returns.push_back(episode_return_[b]);
        r.episode_lengths.push_back(episode_length_[b]);
        out.episode_end_step.push_back(t);
        out.episode_env.push_back(b);
        episode_return_[b] = 0.0;
        episode_length_[b] = 0;
      }
    }
    if (!truncated_rows.empty()) {
      // The time limit cut these episodes: their last state still has a
      // value, which the advantage must see.
      const torch::Tensor index = torch::tensor(truncated_rows, torch::kLong);
      const torch::Tensor final_raw =
          to_tensor(step.final_observations).index_select(0, index);
      const torch::Tensor final_obs = policy.normalize(final_raw);
      r.raw_truncation_observations.index_copy_(0, index + t * envs, final_raw);
      r.truncation_observations.index_copy_(0, index + t * envs, final_obs);
      const torch::Tensor values =
          high_level_value(policy, final_obs, a.option.index_select(0, index));
      for (size_t i = 0; i < truncated_rows.size(); ++i) {
        truncation_value[static_cast<size_t>(t) * envs + truncated_rows[i]] =
            values[static_cast<int64_t>(i)].item<float>();
      }
    }
    // A new episode starts with the dummy previous option.
    const torch::Tensor done =
        torch::from_blob(ended.data(), {envs}, torch::kUInt8).to(torch::kBool);
    prev_options_ =
        torch::where(done, torch::full({envs}, n, torch::kLong), a.option);
  }
  const int64_t total = static_cast<int64_t>(rows);
  r.raw_observations = torch::cat(raws);
  r.observations = torch::cat(obs);
  r.prev_options = torch::cat(prev);
  r.options = torch::cat(opt);
  r.options_sampled = options_sampled.repeat({steps});
  r.actions = torch::cat(actions);
  r.log_prob_high = torch::cat(lph);
  r.log_prob_low = torch::cat(lpl);
  r.value_high = torch::cat(vh);
  r.value_low = torch::cat(vl);
  r.env_rewards = torch::from_blob(rewards.data(), {total}).clone();
  r.terminated = torch::from_blob(terminated.data(), {total}, torch::kUInt8)
                     .to(torch::kBool);
  r.truncated = torch::from_blob(truncated.data(), {total}, torch::kUInt8)
                    .to(torch::kBool);
  r.truncation_value =
      torch::from_blob(truncation_value.data(), {total}).clone();
  r.raw_last_observations = to_tensor(batch_.observations());
  r.last_observations = policy.normalize(r.raw_last_observations);
  r.last_value = high_level_value(policy, r.last_observations, prev_options_);
  return out;
}

void RolloutSlice::save(torch::serialize::OutputArchive& archive) const {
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
    archive.write("env" + std::to_string(first_env_ + i), env);
  }
  torch::serialize::OutputArchive slice;
  slice.write("rng", generator_.get_state());
  slice.write("prev_options", prev_options_.defined()
                                  ? prev_options_
                                  : torch::empty({0}, torch::kLong));
  // from_blob, not torch::tensor: that would round doubles to float.
  slice.write("episode_return",
              torch::from_blob(const_cast<double*>(episode_return_.data()),
                               {static_cast<int64_t>(episode_return_.size())},
                               torch::kDouble)
                  .clone());
  slice.write("episode_length",
              torch::tensor(std::vector<int64_t>(episode_length_.begin(),
                                                 episode_length_.end())));
  archive.write("slice" + std::to_string(first_env_), slice);
}

void RolloutSlice::load(torch::serialize::InputArchive& archive) {
  std::vector<EnvState> states(batch_.size());
  for (size_t i = 0; i < states.size(); ++i) {
    EnvState& e = states[i];
    torch::serialize::InputArchive env;
    archive.read("env" + std::to_string(first_env_ + i), env);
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
  torch::serialize::InputArchive slice;
  archive.read("slice" + std::to_string(first_env_), slice);
  torch::Tensor rng, prev, returns, lengths;
  slice.read("rng", rng);
  slice.read("prev_options", prev);
  slice.read("episode_return", returns);
  slice.read("episode_length", lengths);
  const int64_t envs = batch_.size();
  if ((prev.numel() != 0 && prev.numel() != envs) || returns.numel() != envs ||
      lengths.numel() != envs) {
    throw std::invalid_argument("collector state: the slice from environment " +
                                std::to_string(first_env_) +
                                " has another number of environments; " +
                                "expected " + std::to_string(envs));
  }
  batch_.set_state(states);
  generator_.set_state(rng);
  prev_options_ = prev.numel() == 0 ? torch::Tensor() : prev.clone();
  returns = returns.to(torch::kDouble).contiguous();
  lengths = lengths.to(torch::kLong).contiguous();
  for (int64_t b = 0; b < envs; ++b) {
    episode_return_[b] = returns.data_ptr<double>()[b];
    episode_length_[b] = static_cast<int>(lengths.data_ptr<int64_t>()[b]);
  }
}

SliceRollout join_slices(const std::vector<SliceRollout>& slices) {
  if (slices.empty()) throw std::invalid_argument("join_slices: no slices");
  const int steps = slices.front().rollout.steps;
  SliceRollout out;
  Rollout& r = out.rollout;
  r.steps = steps;
  int first_env = 0;
  struct Ended {
    int step, env;
    double episode_return;
    int length;
  };
  std::vector<Ended> ended;
  for (const SliceRollout& s : slices) {
    if (s.rollout.steps != steps) {
      throw std::invalid_argument("join_slices: slices of " +
                                  std::to_string(s.rollout.steps) + " and " +
                                  std::to_string(steps) + " steps");
    }
    for (size_t e = 0; e < s.episode_end_step.size(); ++e) {
      ended.push_back({s.episode_end_step[e], first_env + s.episode_env[e],
                       s.rollout.episode_returns[e],
                       s.rollout.episode_lengths[e]});
    }
    first_env += s.rollout.envs;
  }
  r.envs = first_env;
  for (const RolloutTensor& t : rollout_tensors()) {
    std::vector<torch::Tensor> parts;
    for (const SliceRollout& s : slices) parts.push_back(s.rollout.*t.field);
    r.*t.field = t.per_step ? interleave(parts, steps) : torch::cat(parts);
  }
  std::stable_sort(ended.begin(), ended.end(),
                   [](const Ended& a, const Ended& b) {
                     return a.step != b.step ? a.step < b.step : a.env < b.env;
                   });
  for (const Ended& e : ended) {
    out.episode_end_step.push_back(e.step);
    out.episode_env.push_back(e.env);
    r.episode_returns.push_back(e.episode_return);
    r.episode_lengths.push_back(e.length);
  }
  return out;
}

}  // namespace hairl
