// The float build's Adam (the one training runs on) takes 1 - beta in double and rounds it once,
// as PyTorch passes value=1 - beta2: 1 - float(0.999) would make the second moment 1.3e-5
// (relative) too small.
#include <gtest/gtest.h>

#include "policy/nn/adam.h"

namespace hmloco::nn {
namespace {

TEST(AdamFloat, MomentsUseOneMinusBetaRoundedOnce) {
  static_assert(sizeof(Scalar) == sizeof(float), "tests/policy link the float network library");
  Matrix w = Matrix::Zero(1, 1), g = Matrix::Constant(1, 1, 3.0f);
  AdamOptions options;  // beta1 0.9, beta2 0.999
  Adam adam({{"w", &w, &g}}, options);
  adam.Step();
  const auto state = adam.StateTensors();  // w.exp_avg, w.exp_avg_sq
  ASSERT_EQ(state.size(), 2u);
  EXPECT_EQ((*state[0].second)(0, 0), static_cast<float>(1.0 - 0.9) * 3.0f);
  EXPECT_EQ((*state[1].second)(0, 0), static_cast<float>(1.0 - 0.999) * 9.0f);
  // The rounding it replaces gives another value: the check above can fail.
  EXPECT_NE(static_cast<float>(1.0 - 0.999) * 9.0f, (1.0f - 0.999f) * 9.0f);
}

}  // namespace
}  // namespace hmloco::nn
