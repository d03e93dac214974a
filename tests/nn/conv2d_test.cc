// Conv2d: a hand-computed case, a direct-loop oracle for multi-channel strided/circular cases in
// both GEMM modes, finite-difference gradients, and geometry errors.
#include "policy/nn/conv2d.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "policy/nn/im2col.h"
#include "tests/nn/grad_check.h"

namespace hmloco::nn {
namespace {

using testing::ExpectGradientsMatch;
using testing::RandomMatrix;

// The definition in conv2d.h, one output element at a time.
Matrix DirectConv(const Conv2dOptions& o, const Matrix& w, const Matrix& b, const Matrix& x) {
  const int ho = (o.height + 2 * o.padding - o.kernel) / o.stride + 1;
  const int wo = (o.width + 2 * o.padding - o.kernel) / o.stride + 1;
  const int k = o.kernel;
  Matrix y(o.out_channels * ho * wo, x.cols());
  for (int n = 0; n < x.cols(); ++n) {
    for (int oc = 0; oc < o.out_channels; ++oc) {
      for (int oy = 0; oy < ho; ++oy) {
        for (int ox = 0; ox < wo; ++ox) {
          double acc = b(oc, 0);
          for (int c = 0; c < o.in_channels; ++c) {
            for (int ky = 0; ky < k; ++ky) {
              for (int kx = 0; kx < k; ++kx) {
                const int iy = oy * o.stride - o.padding + ky;
                int ix = ox * o.stride - o.padding + kx;
                if (o.circular_width) ix = (ix + o.width) % o.width;
                if (iy < 0 || iy >= o.height || ix < 0 || ix >= o.width) continue;
                acc += w(oc, (c * k + ky) * k + kx) * x((c * o.height + iy) * o.width + ix, n);
              }
            }
          }
          y((oc * ho + oy) * wo + ox, n) = acc;
        }
      }
    }
  }
  return y;
}

Matrix Image3x3() {
  Matrix x(9, 1);
  for (int i = 0; i < 9; ++i) x(i, 0) = i + 1;  // [[1,2,3],[4,5,6],[7,8,9]], row-major
  return x;
}

TEST(Conv2dTest, OnesKernelGivesNeighbourhoodSums) {
  std::mt19937_64 rng(1);
  Conv2d conv({.height = 3, .width = 3, .kernel = 3, .stride = 1, .padding = 1}, rng);
  conv.weight().setOnes();
  conv.bias().setConstant(0.5);
  const Matrix& y = conv.Forward(Image3x3());
  ASSERT_EQ(y.rows(), 9);
  const double expected[9] = {12, 21, 16, 27, 45, 33, 24, 39, 28};
  for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(y(i, 0), expected[i] + 0.5) << i;
}

TEST(Conv2dTest, StrideTwoKeepsEveryOtherPixel) {
  std::mt19937_64 rng(1);
  Conv2d conv({.height = 3, .width = 3, .kernel = 3, .stride = 2, .padding = 1}, rng);
  conv.weight().setOnes();
  conv.bias().setZero();
  EXPECT_EQ(conv.out_height(), 2);
  EXPECT_EQ(conv.out_width(), 2);
  const Matrix& y = conv.Forward(Image3x3());
  EXPECT_DOUBLE_EQ(y(0, 0), 12);
  EXPECT_DOUBLE_EQ(y(1, 0), 16);
  EXPECT_DOUBLE_EQ(y(2, 0), 24);
  EXPECT_DOUBLE_EQ(y(3, 0), 28);
}

TEST(Conv2dTest, CircularWidthWrapsColumnsOnly) {
  std::mt19937_64 rng(1);
  Conv2d conv({.height = 3, .width = 3, .circular_width = true}, rng);
  conv.weight().setOnes();
  conv.bias().setZero();
  const Matrix& y = conv.Forward(Image3x3());
  // Each output sums all three columns of the rows in reach; rows still pad with zeros.
  const double expected[9] = {21, 21, 21, 45, 45, 45, 39, 39, 39};
  for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(y(i, 0), expected[i]) << i;
}

TEST(Conv2dTest, KernelOrientationIsRowThenColumn) {
  std::mt19937_64 rng(1);
  Conv2d conv({.height = 3, .width = 3}, rng);
  conv.weight().setZero();
  conv.weight()(0, 0 * 3 + 2) = 1;  // (ky=0, kx=2): reads (oy - 1, ox + 1)
  conv.bias().setZero();
  const Matrix& y = conv.Forward(Image3x3());
  const double expected[9] = {0, 0, 0, 2, 3, 0, 5, 6, 0};
  for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(y(i, 0), expected[i]) << i;
}

struct Case {
  Conv2dOptions options;
  ConvGemmMode mode;
};

class Conv2dCaseTest : public ::testing::TestWithParam<Case> {};

TEST_P(Conv2dCaseTest, MatchesDirectConvolution) {
  const Case& c = GetParam();
  std::mt19937_64 rng(3);
  Conv2d conv(c.options, rng);
  conv.set_gemm_mode(c.mode);
  const Matrix x = RandomMatrix(conv.in_dim(), 3, rng);
  const Matrix y = conv.Forward(x);
  const Matrix ref = DirectConv(c.options, conv.weight(), conv.bias(), x);
  ASSERT_EQ(y.rows(), ref.rows());
  EXPECT_LT((y - ref).cwiseAbs().maxCoeff(), 1e-12);
}

TEST_P(Conv2dCaseTest, GradientsMatchFiniteDifferences) {
  const Case& c = GetParam();
  std::mt19937_64 rng(4);
  Conv2d conv(c.options, rng);
  conv.set_gemm_mode(c.mode);
  ExpectGradientsMatch(conv, RandomMatrix(conv.in_dim(), 2, rng), 1e-7);
}

INSTANTIATE_TEST_SUITE_P(
    Geometries, Conv2dCaseTest,
    ::testing::Values(
        Case{{.in_channels = 2, .out_channels = 3, .height = 5, .width = 6, .stride = 1},
             ConvGemmMode::kBatched},
        Case{{.in_channels = 2, .out_channels = 3, .height = 5, .width = 6, .stride = 2},
             ConvGemmMode::kBatched},
        Case{{.in_channels = 2,
              .out_channels = 3,
              .height = 5,
              .width = 7,
              .stride = 2,
              .circular_width = true},
             ConvGemmMode::kBatched},
        Case{{.in_channels = 3,
              .out_channels = 2,
              .height = 4,
              .width = 5,
              .stride = 1,
              .padding = 0},
             ConvGemmMode::kBatched},
        Case{{.in_channels = 2, .out_channels = 3, .height = 5, .width = 6, .stride = 2},
             ConvGemmMode::kPerImage},
        Case{{.in_channels = 2,
              .out_channels = 2,
              .height = 4,
              .width = 6,
              .stride = 1,
              .circular_width = true},
             ConvGemmMode::kPerImage}));

TEST(Conv2dTest, OutputSizeFormula) {
  std::mt19937_64 rng(5);
  // The depth encoder's chain: 120 x 160 -> 60 x 80 -> 30 x 40 -> 15 x 20 -> 8 x 10.
  int h = 120, w = 160;
  const int expect_h[4] = {60, 30, 15, 8}, expect_w[4] = {80, 40, 20, 10};
  for (int i = 0; i < 4; ++i) {
    Conv2d conv({.height = h, .width = w, .stride = 2}, rng);
    EXPECT_EQ(conv.out_height(), expect_h[i]);
    EXPECT_EQ(conv.out_width(), expect_w[i]);
    h = conv.out_height();
    w = conv.out_width();
  }
}

TEST(Conv2dTest, DisabledInputGradientStillAccumulatesParameters) {
  std::mt19937_64 rng(6);
  Conv2d conv({.in_channels = 1, .out_channels = 2, .height = 4, .width = 4}, rng);
  conv.set_input_grad_enabled(false);
  const Matrix x = RandomMatrix(16, 2, rng);
  conv.ZeroGrad();
  conv.Forward(x);
  EXPECT_EQ(conv.Backward(Matrix::Ones(conv.out_dim(), 2)).size(), 0);
  EXPECT_GT(conv.weight_grad().norm(), 0.0);
  EXPECT_DOUBLE_EQ(conv.bias_grad()(0, 0), 2.0 * 16);  // ones over 16 pixels x 2 images
}

TEST(Conv2dTest, RejectsBadGeometryAndInput) {
  std::mt19937_64 rng(7);
  EXPECT_THROW(Conv2d({.height = 0, .width = 4}, rng), std::invalid_argument);
  EXPECT_THROW(Conv2d({.height = 4, .width = 4, .padding = 3}, rng), std::invalid_argument);
  EXPECT_THROW(Conv2d({.out_channels = 0, .height = 4, .width = 4}, rng), std::invalid_argument);
  Conv2d conv({.height = 4, .width = 4}, rng);
  EXPECT_THROW(conv.Forward(Matrix::Zero(15, 1)), std::invalid_argument);
}

TEST(Im2ColTest, Col2ImIsTheAdjoint) {
  std::mt19937_64 rng(8);
  for (bool circular : {false, true}) {
    const ConvGeometry g{.channels = 2,
                         .height = 5,
                         .width = 7,
                         .kernel = 3,
                         .stride = 2,
                         .padding = 1,
                         .circular_width = circular};
    const Matrix x = RandomMatrix(g.in_size(), 3, rng);
    Matrix patches, back;
    Im2Col(g, x, &patches);
    const Matrix q =
        RandomMatrix(static_cast<int>(patches.rows()), static_cast<int>(patches.cols()), rng);
    Col2Im(g, q, 3, &back);
    EXPECT_NEAR(patches.cwiseProduct(q).sum(), x.cwiseProduct(back).sum(), 1e-10);
  }
}

}  // namespace
}  // namespace hmloco::nn
