// What a run reports of its policy: evaluations, the final report
// (result.yaml) and the options it sees in demos.
#include <torch/torch.h>

#include <cmath>
#include <sstream>

#include "hairl/il/demo_batch.h"
#include "hairl/il/estep.h"
#include "hairl/il/trainer.h"
#include "hairl/rl/segments.h"
#include "hairl/sim/task.h"
#include "trainer_state.h"

namespace hairl {

EpisodeStats Trainer::evaluate(int episodes, ActMode mode) const {
  return evaluate_policy(*s_->policy(), s_->run->model, s_->run->task, episodes,
                         derive_seed(s_->config.seed, seed_stream::kReport),
                         mode);
}

Trainer::Report Trainer::report(int episodes) const {
  Report report;
  report.deterministic = evaluate(episodes, ActMode::kDeterministic);
  if (s_->options() > 1) {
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
      << "\ndemo_steps: " << s.demos.steps()
      << "\ndemo_return: " << s.demos.mean_return
      << "\nbest_eval_return: " << s.evaluation->best_return()
      << "\nfinal_episodes: " << stats.returns.size()
      << "\nfinal_mean: " << stats.mean() << "\nfinal_std: " << stats.std()
      << "\nfinal_min: " << stats.min() << "\nfinal_max: " << stats.max();
  if (s.run->task->has_goal()) {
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
    if (s.run->task->has_goal()) {
      out << "\nsampled_options_success_rate: " << sampled.success_rate();
    }
  }
  out << "\npolicy: " << s.files.policy << "\n";
  s.record->write_result(out.str());
  return report;
}

std::vector<std::vector<int64_t>> Trainer::infer_options(
    const Demonstrations& demos) const {
  const State& s = *s_;
  const Policy& policy = s.policy();
  if (demos.observation_size != policy->observation_size() ||
      demos.action_size != policy->action_size()) {
    throw std::invalid_argument(
        "infer_options: the demonstrations have other sizes than the policy");
  }
  std::vector<std::vector<int64_t>> labels;
  for (const DemoEpisode& e : demos.episodes) {
    const EpisodeTensors t = episode_tensors(e);
    const torch::Tensor options =
        viterbi_options(*policy, policy->normalize(t.observations),
                        s.limits->clip(t.actions), t.whole);
    labels.emplace_back(options.data_ptr<int64_t>(),
                        options.data_ptr<int64_t>() + options.numel());
  }
  return labels;
}

}  // namespace hairl
