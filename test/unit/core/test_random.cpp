#include <gtest/gtest.h>

#include <cmath>

#include "hairl/core/random.h"

namespace hairl {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(5), b(5), c(6);
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform(-1, 1);
    EXPECT_EQ(x, b.uniform(-1, 1));
    EXPECT_NE(x, c.uniform(-1, 1));
  }
}

TEST(Rng, UniformAndNormalMoments) {
  Rng rng(1);
  const int n = 200000;
  double sum = 0, sum_sq = 0, nsum = 0, nsum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform(-2, 4);
    ASSERT_GE(u, -2);
    ASSERT_LT(u, 4);
    sum += u;
    sum_sq += u * u;
    const double z = rng.normal(1.0, 0.5);
    nsum += z;
    nsum_sq += z * z;
  }
  // Mean 1 and variance 3 for U(-2, 4); mean 1, variance 0.25 for N(1, 0.5).
  // Five standard errors: fails by chance with probability < 1e-6.
  EXPECT_NEAR(sum / n, 1.0, 5 * std::sqrt(3.0 / n));
  EXPECT_NEAR(sum_sq / n - std::pow(sum / n, 2), 3.0, 0.05);
  EXPECT_NEAR(nsum / n, 1.0, 5 * std::sqrt(0.25 / n));
  EXPECT_NEAR(nsum_sq / n - std::pow(nsum / n, 2), 0.25, 0.005);
}

TEST(Rng, StateRoundTripContinuesTheStream) {
  Rng a(9);
  a.normal(0, 1);  // leaves a spare normal in the state
  Rng b(123);
  b.set_state(a.state());
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.normal(0, 1), b.normal(0, 1));
  EXPECT_THROW(b.set_state("not a state"), std::invalid_argument);
}

TEST(Rng, DerivedSeedsDiffer) {
  EXPECT_NE(derive_seed(0, 1), derive_seed(1, 0));
  EXPECT_NE(derive_seed(0, 0), derive_seed(0, 1));
  EXPECT_EQ(derive_seed(3, 4), derive_seed(3, 4));
}

}  // namespace
}  // namespace hairl
