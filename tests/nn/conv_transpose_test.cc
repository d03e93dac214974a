// ConvTranspose2d: a hand-computed case (torch's ConvTranspose2d on a 2x2 image), the adjoint
// relation with Conv2d, the mirrored encoder/decoder sizes, and finite-difference gradients.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "policy/nn/conv2d.h"
#include "policy/nn/conv_transpose2d.h"
#include "tests/nn/grad_check.h"

namespace hmloco::nn {
namespace {

using testing::ExpectGradientsMatch;
using testing::RandomMatrix;

TEST(ConvTranspose2dTest, OnesKernelOnTwoByTwo) {
  std::mt19937_64 rng(1);
  ConvTranspose2d up({.out_height = 3, .out_width = 3}, rng);
  ASSERT_EQ(up.in_height(), 2);
  ASSERT_EQ(up.in_width(), 2);
  EXPECT_EQ(up.output_padding_height(), 0);
  up.weight().setOnes();
  up.bias().setZero();
  Matrix x(4, 1);
  x << 1, 2, 3, 4;
  const Matrix& y = up.Forward(x);
  const double expected[9] = {1, 3, 2, 4, 10, 6, 3, 7, 4};
  ASSERT_EQ(y.rows(), 9);
  for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(y(i, 0), expected[i]) << i;
}

TEST(ConvTranspose2dTest, IsTheAdjointOfConv2dWithTheSameWeight) {
  std::mt19937_64 rng(2);
  for (bool circular : {false, true}) {
    ConvTranspose2d up({.in_channels = 3,
                        .out_channels = 2,
                        .out_height = 7,
                        .out_width = 10,
                        .circular_width = circular},
                       rng);
    Conv2d down({.in_channels = 2,
                 .out_channels = 3,
                 .height = 7,
                 .width = 10,
                 .stride = 2,
                 .circular_width = circular},
                rng);
    down.weight() = up.weight();  // both (3 x 2*9)
    down.bias().setZero();
    up.bias().setZero();
    const Matrix x = RandomMatrix(up.in_dim(), 2, rng);
    const Matrix y = RandomMatrix(up.out_dim(), 2, rng);
    EXPECT_NEAR(up.Forward(x).cwiseProduct(y).sum(), x.cwiseProduct(down.Forward(y)).sum(), 1e-10);
  }
}

TEST(ConvTranspose2dTest, MirrorsTheEncoderSizes) {
  std::mt19937_64 rng(3);
  // Depth 120 x 160 and LiDAR 40 x 276 after 4 stride-2 convolutions, and back.
  const int sizes[2][5][2] = {{{120, 160}, {60, 80}, {30, 40}, {15, 20}, {8, 10}},
                              {{40, 276}, {20, 138}, {10, 69}, {5, 35}, {3, 18}}};
  for (const auto& chain : sizes) {
    for (int i = 4; i > 0; --i) {
      ConvTranspose2d up({.out_height = chain[i - 1][0], .out_width = chain[i - 1][1]}, rng);
      EXPECT_EQ(up.in_height(), chain[i][0]);
      EXPECT_EQ(up.in_width(), chain[i][1]);
      // torch: out = (in - 1) * 2 - 2 + 3 + output_padding.
      EXPECT_EQ((up.in_height() - 1) * 2 + 1 + up.output_padding_height(), chain[i - 1][0]);
      EXPECT_EQ((up.in_width() - 1) * 2 + 1 + up.output_padding_width(), chain[i - 1][1]);
    }
  }
}

TEST(ConvTranspose2dTest, GradientsMatchFiniteDifferences) {
  std::mt19937_64 rng(4);
  for (bool circular : {false, true}) {
    ConvTranspose2d up({.in_channels = 3,
                        .out_channels = 2,
                        .out_height = 6,
                        .out_width = 7,
                        .circular_width = circular},
                       rng);
    ExpectGradientsMatch(up, RandomMatrix(up.in_dim(), 2, rng), 1e-7);
  }
  ConvTranspose2d unit_stride(
      {.in_channels = 2, .out_channels = 2, .out_height = 4, .out_width = 5, .stride = 1}, rng);
  ExpectGradientsMatch(unit_stride, RandomMatrix(unit_stride.in_dim(), 2, rng), 1e-7);
}

TEST(ConvTranspose2dTest, RejectsWrongInput) {
  std::mt19937_64 rng(5);
  ConvTranspose2d up({.out_height = 6, .out_width = 6}, rng);
  EXPECT_THROW(up.Forward(Matrix::Zero(10, 1)), std::invalid_argument);
  EXPECT_THROW(ConvTranspose2d({.in_channels = 0, .out_height = 6, .out_width = 6}, rng),
               std::invalid_argument);
}

}  // namespace
}  // namespace hmloco::nn
