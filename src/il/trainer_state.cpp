// A run's state.pt: everything a stopped run needs to go on bit for bit.
#include "trainer_state.h"

#include <sstream>

#include "hairl/io/checked_file.h"
#include "hairl/nn/optimizer_state.h"

namespace hairl {

void Trainer::State::save_state() const {
  torch::serialize::OutputArchive archive;
  archive.write("config", c10::IValue(trainer_config_to_yaml(config)));
  archive.write("counters", torch::tensor({static_cast<int64_t>(iteration),
                                           static_cast<int64_t>(env_steps)}));
  // from_blob, not torch::tensor: that would round doubles to float.
  double figures[] = {seconds, evaluation->best_return(), demos.mean_return};
  archive.write("figures",
                torch::from_blob(figures, {3}, torch::kDouble).clone());
  archive.write("torch_rng", generator.get_state());
  run->save(archive);
  if (reward) reward->save(archive);
  if (given_reward) {
    archive.write("given_reward", c10::IValue(given_reward_bytes));
  }
  if (posterior) {
    torch::serialize::OutputArchive module;
    posterior->save(module);
    archive.write("posterior", module);
    save_optimizer(archive, "posterior_optimizer", *posterior_optimizer);
  }
  if (cloning) save_optimizer(archive, "bc_optimizer", cloning->optimizer());
  demos.save(archive);
  std::ostringstream payload;
  archive.save_to(payload);
  write_checked_file(files.state, kTrainerStateKind, kTrainerStateVersion,
                     payload.str());
}

void Trainer::State::load_state(torch::serialize::InputArchive& archive) {
  torch::Tensor counters, figures, rng;
  archive.read("counters", counters);
  archive.read("figures", figures);
  archive.read("torch_rng", rng);
  iteration = static_cast<int>(counters[0].item<int64_t>());
  env_steps = static_cast<uint64_t>(counters[1].item<int64_t>());
  seconds = figures[0].item<double>();
  evaluation->restore_best_return(figures[1].item<double>());
  run->load(archive);
  policy()->eval();
  if (reward) reward->load(archive);
  if (algo.imitation == Imitation::kNone) {
    c10::IValue bytes;
    archive.read("given_reward", bytes);
    set_given_reward(bytes.toStringRef(), files.state + ": given_reward");
  }
  if (posterior) {
    torch::serialize::InputArchive module;
    archive.read("posterior", module);
    posterior->load(module);
    load_optimizer(archive, "posterior_optimizer", *posterior_optimizer);
  }
  if (cloning) load_optimizer(archive, "bc_optimizer", cloning->optimizer());
  demos.load(archive);
  demos.mean_return = figures[2].item<double>();
  generator.set_state(rng);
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
  check("policy", policy()->parameters());
  if (reward) check("discriminator", reward->parameters());
  if (posterior) check("posterior", posterior->parameters());
}

}  // namespace hairl
