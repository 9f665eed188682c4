// An optimizer's state saved and loaded mid-run steps on as the optimizer
// that was never saved.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hairl/nn/optimizer_state.h"

namespace {

struct Params {
  torch::Tensor reached, unreached;
  std::unique_ptr<torch::optim::Adam> adam;
  explicit Params(const torch::Tensor& start) {
    reached = start.clone().requires_grad_(true);
    unreached = start.clone().requires_grad_(true);
    adam = std::make_unique<torch::optim::Adam>(
        std::vector<torch::Tensor>{reached, unreached},
        torch::optim::AdamOptions(0.1));
  }
  // Both parameters in the loss, or only the first (as a minibatch without
  // an episode start leaves the initial option's logits out).
  void step(bool both) {
    adam->zero_grad();
    torch::Tensor loss = (reached - 3).pow(2).sum();
    if (both) loss = loss + (unreached - 3).pow(2).sum();
    loss.backward();
    adam->step();
  }
};

// Adam skips a parameter without a gradient, and zero_grad keeps a gradient
// once there is one: after a load, a parameter the loss does not reach must
// go on moving on its momentum as in the process that saved the state.
TEST(OptimizerState, AResumedAdamTakesTheStepsOfParametersTheLossMisses) {
  const torch::Tensor start = torch::tensor({0.5, -1.0});
  Params uninterrupted(start);
  uninterrupted.step(true);
  torch::serialize::OutputArchive saved;
  hairl::save_optimizer(saved, "adam", *uninterrupted.adam);
  std::stringstream bytes;
  saved.save_to(bytes);

  Params resumed(start);
  {
    torch::NoGradGuard no_grad;
    resumed.reached.copy_(uninterrupted.reached);
    resumed.unreached.copy_(uninterrupted.unreached);
  }
  torch::serialize::InputArchive loaded;
  loaded.load_from(bytes);
  hairl::load_optimizer(loaded, "adam", *resumed.adam);

  const torch::Tensor before = uninterrupted.unreached.detach().clone();
  for (int i = 0; i < 3; ++i) {
    uninterrupted.step(false);
    resumed.step(false);
  }
  // The uninterrupted run's parameter moved: the test covers the case.
  EXPECT_FALSE(torch::equal(uninterrupted.unreached, before));
  EXPECT_TRUE(torch::equal(resumed.unreached, uninterrupted.unreached));
  EXPECT_TRUE(torch::equal(resumed.reached, uninterrupted.reached));
}

// A parameter the optimizer never stepped gets no gradient from the load.
TEST(OptimizerState, AParameterNeverSteppedStaysWithoutAGradient) {
  Params fresh(torch::tensor({1.0}));
  torch::serialize::OutputArchive saved;
  hairl::save_optimizer(saved, "adam", *fresh.adam);
  std::stringstream bytes;
  saved.save_to(bytes);
  Params other(torch::tensor({1.0}));
  torch::serialize::InputArchive loaded;
  loaded.load_from(bytes);
  hairl::load_optimizer(loaded, "adam", *other.adam);
  EXPECT_FALSE(other.reached.grad().defined());
  EXPECT_FALSE(other.unreached.grad().defined());
}

}  // namespace
