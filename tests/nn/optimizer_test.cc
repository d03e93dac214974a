// Adam/AdamW steps and gradient clipping against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "policy/nn/adam.h"
#include "policy/nn/grad_clip.h"

namespace hmloco::nn {
namespace {

struct ScalarParam {
  Matrix value = Matrix::Constant(1, 1, 1.0);
  Matrix grad = Matrix::Zero(1, 1);
  std::vector<Param> Params() { return {{"p", &value, &grad}}; }
};

TEST(AdamTest, TwoStepsOnAScalarMatchHandComputation) {
  ScalarParam s;
  Adam adam(s.Params(), {.lr = 0.1, .beta1 = 0.9, .beta2 = 0.999, .eps = 1e-8});
  // Step 1, g = 0.5: m = 0.05, v = 2.5e-4, m^ = 0.5, v^ = 0.25, p = 1 - 0.1 * 0.5 / (0.5 + eps).
  s.grad(0, 0) = 0.5;
  adam.Step();
  EXPECT_EQ(adam.step_count(), 1);
  EXPECT_NEAR(s.value(0, 0), 1.0 - 0.1 * 0.5 / (0.5 + 1e-8), 1e-15);
  // Step 2, g = -0.25: m = 0.045 - 0.025 = 0.02, v = 0.999 * 2.5e-4 + 0.001 * 0.0625 =
  // 3.1225e-4, m^ = 0.02 / 0.19, v^ = 3.1225e-4 / 0.001999.
  s.grad(0, 0) = -0.25;
  adam.Step();
  const double m_hat = 0.02 / 0.19, v_hat = 3.1225e-4 / 0.001999;
  const double expected = 0.900000002 - 0.1 * m_hat / (std::sqrt(v_hat) + 1e-8);
  EXPECT_NEAR(s.value(0, 0), expected, 1e-12);
  EXPECT_NEAR(s.value(0, 0), 0.8733662987078463, 1e-12);
  // The moments are exposed by name for checkpoints.
  auto state = adam.StateTensors();
  ASSERT_EQ(state.size(), 2u);
  EXPECT_EQ(state[0].first, "p.exp_avg");
  EXPECT_EQ(state[1].first, "p.exp_avg_sq");
  EXPECT_NEAR((*state[0].second)(0, 0), 0.02, 1e-15);
  EXPECT_NEAR((*state[1].second)(0, 0), 3.1225e-4, 1e-15);
}

TEST(AdamTest, FirstStepMovesEachElementByTheLearningRate) {
  // With bias correction the first step is lr * g / (|g| + eps) ~ lr * sign(g).
  Matrix value = Matrix::Zero(2, 2), grad(2, 2);
  grad << 3.0, -0.001, 100.0, -7.0;
  Adam adam({{"w", &value, &grad}}, {.lr = 0.01});
  adam.Step();
  EXPECT_NEAR(value(0, 0), -0.01, 1e-9);
  EXPECT_NEAR(value(1, 0), -0.01, 1e-9);
  EXPECT_NEAR(value(0, 1), 0.01, 1e-7);
  EXPECT_NEAR(value(1, 1), 0.01, 1e-9);
}

TEST(AdamTest, CoupledWeightDecayAddsToTheGradient) {
  ScalarParam s;  // p = 1, g = 0: the effective gradient is wd * p = 0.1.
  Adam adam(s.Params(), {.lr = 0.1, .weight_decay = 0.1});
  adam.Step();
  EXPECT_NEAR(s.value(0, 0), 1.0 - 0.1 * 0.1 / (0.1 + 1e-8), 1e-12);
  EXPECT_EQ(adam.Name(), "Adam");
}

TEST(AdamWTest, DecoupledDecayShrinksTheParameter) {
  ScalarParam s;  // g = 0: the Adam term is 0 / (0 + eps) = 0; only p *= 1 - lr wd remains.
  AdamW adamw(s.Params(), {.lr = 0.1, .weight_decay = 0.1});
  EXPECT_EQ(adamw.Name(), "AdamW");
  adamw.Step();
  EXPECT_NEAR(s.value(0, 0), 0.99, 1e-15);
  s.grad(0, 0) = 0.5;  // second step: p = 0.99 * 0.99 - lr * m^ / (sqrt(v^) + eps)
  adamw.Step();
  const double m_hat = 0.05 / 0.19, v_hat = 2.5e-4 / 0.001999;
  EXPECT_NEAR(s.value(0, 0), 0.99 * 0.99 - 0.1 * m_hat / (std::sqrt(v_hat) + 1e-8), 1e-12);
}

TEST(AdamTest, LearningRateIsSettable) {
  ScalarParam s;
  Adam adam(s.Params(), {.lr = 0.1});
  adam.set_learning_rate(0.02);
  EXPECT_EQ(adam.learning_rate(), 0.02);
  s.grad(0, 0) = 1.0;
  adam.Step();
  EXPECT_NEAR(s.value(0, 0), 1.0 - 0.02, 1e-9);
  adam.ZeroGrad();
  EXPECT_EQ(s.grad(0, 0), 0.0);
}

TEST(GradClipTest, ScalesToMaxNormAndReturnsThePreClipNorm) {
  Matrix v1 = Matrix::Zero(2, 1), g1(2, 1), v2 = Matrix::Zero(1, 1), g2(1, 1);
  g1 << 3.0, 4.0;
  g2 << 12.0;  // global norm sqrt(9 + 16 + 144) = 13
  std::vector<Param> params = {{"a", &v1, &g1}, {"b", &v2, &g2}};
  EXPECT_NEAR(ClipGradNorm(params, 6.5), 13.0, 1e-12);
  const double scale = 6.5 / (13.0 + 1e-6);
  EXPECT_NEAR(g1(0, 0), 3.0 * scale, 1e-12);
  EXPECT_NEAR(g1(1, 0), 4.0 * scale, 1e-12);
  EXPECT_NEAR(g2(0, 0), 12.0 * scale, 1e-12);
  EXPECT_NEAR(GradNorm(params), 6.5, 1e-6);
  // Below the threshold nothing changes.
  EXPECT_NEAR(ClipGradNorm(params, 100.0), 13.0 * scale, 1e-12);
  EXPECT_NEAR(g2(0, 0), 12.0 * scale, 1e-12);
}

}  // namespace
}  // namespace hmloco::nn
