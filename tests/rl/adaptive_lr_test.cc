// The rsl_rl KL-adaptive learning-rate rule, including its bounds.
#include "rl/adaptive_lr.h"

#include <gtest/gtest.h>

namespace hmloco::rl {
namespace {

TEST(AdaptiveLrTest, DividesAboveTwiceDesiredMultipliesBelowHalf) {
  AdaptiveLrConfig c;  // desired 0.01, factor 1.5, [1e-5, 1e-2]
  EXPECT_DOUBLE_EQ(AdaptLearningRate(1e-3, 0.021, c), 1e-3 / 1.5);
  EXPECT_DOUBLE_EQ(AdaptLearningRate(1e-3, 0.004, c), 1e-3 * 1.5);
  // Between desired / 2 and 2 x desired (boundaries included): unchanged.
  EXPECT_DOUBLE_EQ(AdaptLearningRate(1e-3, 0.01, c), 1e-3);
  EXPECT_DOUBLE_EQ(AdaptLearningRate(1e-3, 0.02, c), 1e-3);
  EXPECT_DOUBLE_EQ(AdaptLearningRate(1e-3, 0.005, c), 1e-3);
  // A KL of exactly zero (no change at all) does not raise the rate.
  EXPECT_DOUBLE_EQ(AdaptLearningRate(1e-3, 0.0, c), 1e-3);
}

TEST(AdaptiveLrTest, StaysWithinBounds) {
  AdaptiveLrConfig c;
  EXPECT_DOUBLE_EQ(AdaptLearningRate(1.2e-5, 1.0, c), 1e-5);
  EXPECT_DOUBLE_EQ(AdaptLearningRate(9e-3, 1e-4, c), 1e-2);
  double lr = 1e-3;
  for (int i = 0; i < 100; ++i) lr = AdaptLearningRate(lr, 1.0, c);
  EXPECT_DOUBLE_EQ(lr, c.min_lr);
  for (int i = 0; i < 100; ++i) lr = AdaptLearningRate(lr, 1e-6, c);
  EXPECT_DOUBLE_EQ(lr, c.max_lr);
}

TEST(AdaptiveLrTest, CustomConfig) {
  AdaptiveLrConfig c{.desired_kl = 0.02, .factor = 2.0, .min_lr = 1e-4, .max_lr = 1e-3};
  EXPECT_DOUBLE_EQ(AdaptLearningRate(4e-4, 0.05, c), 2e-4);
  EXPECT_DOUBLE_EQ(AdaptLearningRate(4e-4, 0.005, c), 8e-4);
  EXPECT_DOUBLE_EQ(AdaptLearningRate(4e-4, 0.03, c), 4e-4);
}

}  // namespace
}  // namespace hmloco::rl
