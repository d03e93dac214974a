// Losses: values on hand-computed cases and finite-difference gradients (central differences,
// h = 1e-6, relative error < 1e-7 in double; L1/Huber evaluated away from their kinks).
#include "policy/nn/loss.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "tests/nn/grad_check.h"

namespace hmloco::nn {
namespace {

using testing::RandomMatrix;
using testing::RelError;

using LossFn = std::function<double(const Matrix&, const Matrix&, Matrix*)>;

double LossGradientError(const LossFn& loss, const Matrix& pred, const Matrix& target) {
  Matrix grad;
  loss(pred, target, &grad);
  Matrix numeric(pred.rows(), pred.cols());
  Matrix p = pred;
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double v = p.data()[i];
    p.data()[i] = v + h;
    const double lp = loss(p, target, nullptr);
    p.data()[i] = v - h;
    const double lm = loss(p, target, nullptr);
    p.data()[i] = v;
    numeric.data()[i] = (lp - lm) / (2 * h);
  }
  EXPECT_GT(grad.norm(), 0.0);
  return RelError(grad, numeric);
}

TEST(LossTest, MseValueAndGradient) {
  Matrix pred(2, 2), target = Matrix::Zero(2, 2), grad;
  pred << 1, 2, 3, 4;
  EXPECT_DOUBLE_EQ(MseLoss(pred, target, &grad), 30.0 / 4.0);
  EXPECT_DOUBLE_EQ(grad(1, 1), 2.0 * 4.0 / 4.0);
  std::mt19937_64 rng(1);
  EXPECT_LT(LossGradientError(MseLoss, RandomMatrix(3, 5, rng), RandomMatrix(3, 5, rng)), 1e-7);
}

TEST(LossTest, L1ValueAndGradient) {
  Matrix pred(1, 4), target = Matrix::Zero(1, 4);
  pred << 1, -2, 3, -4;
  EXPECT_DOUBLE_EQ(L1Loss(pred, target, nullptr), 10.0 / 4.0);
  std::mt19937_64 rng(2);
  const Matrix t = RandomMatrix(3, 5, rng);
  const Matrix p = t + Matrix::Constant(3, 5, 0.5) + RandomMatrix(3, 5, rng).cwiseAbs();
  EXPECT_LT(LossGradientError(L1Loss, p, t), 1e-7);
}

TEST(LossTest, HuberValueAndGradient) {
  Matrix pred(1, 2), target = Matrix::Zero(1, 2);
  pred << 0.5, -3.0;  // delta 1: 0.5 * 0.25 and 1 * (3 - 0.5)
  EXPECT_DOUBLE_EQ(HuberLoss(pred, target, 1.0, nullptr), (0.125 + 2.5) / 2.0);
  std::mt19937_64 rng(3);
  const auto huber = [](const Matrix& p, const Matrix& t, Matrix* g) {
    return HuberLoss(p, t, 0.7, g);
  };
  // Residuals 0.1..0.5 (quadratic side) and 1.0..1.5 (linear side), away from |d| = 0.7.
  Matrix t = RandomMatrix(2, 6, rng), p = t;
  for (int c = 0; c < 6; ++c) {
    p(0, c) += (c % 2 ? -1 : 1) * (0.1 + 0.08 * c);
    p(1, c) += (c % 2 ? 1 : -1) * (1.0 + 0.1 * c);
  }
  EXPECT_LT(LossGradientError(huber, p, t), 1e-7);
}

TEST(LossTest, RejectsShapeMismatch) {
  EXPECT_THROW(MseLoss(Matrix::Zero(2, 2), Matrix::Zero(2, 3), nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace hmloco::nn
