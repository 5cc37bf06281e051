#include "core/common/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace roomslam {
namespace {

TEST(Random, SameSeedSameDraws) {
  Random a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.Gaussian(1.0);
    EXPECT_EQ(x, b.Gaussian(1.0));
    differs = differs || x != c.Gaussian(1.0);
  }
  EXPECT_TRUE(differs);
}

TEST(Random, GaussianHasTheRequestedMoments) {
  Random random(7);
  const int n = 200000;
  double sum = 0, sum_squares = 0;
  for (int i = 0; i < n; ++i) {
    const double x = random.Gaussian(2.0);
    sum += x;
    sum_squares += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum_squares / n - mean * mean), 2.0, 0.02);
  EXPECT_EQ(random.Gaussian(0.0), 0.0);
}

TEST(Random, UniformStaysInRange) {
  Random random(1);
  for (int i = 0; i < 10000; ++i) {
    const double u = random.Uniform(-1.0, 3.0);
    ASSERT_GE(u, -1.0);
    ASSERT_LT(u, 3.0);
  }
}

}  // namespace
}  // namespace roomslam
