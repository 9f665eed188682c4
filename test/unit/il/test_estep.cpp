// The E-step: Viterbi over the options, and label agreement.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "hairl/il/estep.h"
#include "hairl/il/label_agreement.h"

namespace hairl {
namespace {

double path_score(const torch::Tensor& high, const torch::Tensor& low,
                  const std::vector<int64_t>& path) {
  const int64_t n = low.size(1);
  double score =
      high[0][n][path[0]].item<double>() + low[0][path[0]].item<double>();
  for (size_t t = 1; t < path.size(); ++t) {
    score += high[t][path[t - 1]][path[t]].item<double>() +
             low[t][path[t]].item<double>();
  }
  return score;
}

TEST(Viterbi, FindsTheBestPathOfABruteForceEnumeration) {
  torch::manual_seed(3);
  for (int trial = 0; trial < 5; ++trial) {
    const int64_t length = 6, n = 3;
    const torch::Tensor high =
        torch::log_softmax(torch::randn({length, n + 1, n}) * 2, -1)
            .to(torch::kDouble);
    const torch::Tensor low = torch::randn({length, n}, torch::kDouble) * 3;
    double best = -INFINITY;
    std::vector<int64_t> path(length);
    for (int64_t code = 0; code < 729; ++code) {  // 3^6 paths
      int64_t c = code;
      for (int64_t t = 0; t < length; ++t, c /= n) path[t] = c % n;
      best = std::max(best, path_score(high, low, path));
    }
    const std::vector<int64_t> found = viterbi_path(high, low);
    ASSERT_EQ(found.size(), static_cast<size_t>(length));
    EXPECT_NEAR(path_score(high, low, found), best, 1e-9) << "trial " << trial;
  }
}

TEST(Viterbi, LabelAgreementTakesTheBestRenaming) {
  EXPECT_DOUBLE_EQ(label_agreement({1, 1, 0, 0}, {0, 0, 1, 1}, 2), 1.0);
  EXPECT_DOUBLE_EQ(label_agreement({1, 1, 1, 0}, {0, 0, 1, 1}, 2), 0.75);
  EXPECT_THROW(label_agreement({0, 1}, {0}, 2), std::invalid_argument);
  EXPECT_THROW(label_agreement({0, 2}, {0, 1}, 2), std::invalid_argument);
}

TEST(Viterbi, ManyToOneAgreementLetsOptionsShareALabel) {
  // Options 0 and 2 both stand for label 1; option 1 for label 0.
  EXPECT_DOUBLE_EQ(many_to_one_agreement({0, 2, 1, 1}, {1, 1, 0, 0}, 3), 1.0);
  EXPECT_DOUBLE_EQ(label_agreement({0, 2, 1, 1}, {1, 1, 0, 0}, 3), 0.75);
  // More true labels than options: option 0 takes its most frequent one.
  EXPECT_DOUBLE_EQ(many_to_one_agreement({0, 0, 0, 1}, {2, 2, 3, 0}, 2), 0.75);
  EXPECT_THROW(many_to_one_agreement({0, 1}, {0}, 2), std::invalid_argument);
  EXPECT_THROW(many_to_one_agreement({0, 2}, {0, 1}, 2), std::invalid_argument);
  EXPECT_THROW(many_to_one_agreement({0, 1}, {0, -1}, 2),
               std::invalid_argument);
}

}  // namespace
}  // namespace hairl
