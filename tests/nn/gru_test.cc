// GRU: the cell against PyTorch's equations written out, finite-difference gradients of one
// step and of a 2-layer GRU through 4 steps with a loss at every step (inputs, initial state,
// every parameter), step-wise == whole-sequence training passes, and the inference step.
#include "policy/nn/gru.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

#include "tests/nn/grad_check.h"

namespace hmloco::nn {
namespace {

using testing::RandomMatrix;
using testing::RelError;

double Sigmoid(double v) { return 1.0 / (1.0 + std::exp(-v)); }

// PyTorch's GRU equations, one column at a time.
Matrix ReferenceStep(GruCell& cell, const Matrix& x, const Matrix& h) {
  const int H = cell.hidden_dim();
  const Matrix gi = cell.weight_ih() * x;
  const Matrix gh = cell.weight_hh() * h;
  Matrix out(H, x.cols());
  for (int b = 0; b < x.cols(); ++b) {
    for (int i = 0; i < H; ++i) {
      const double r = Sigmoid(gi(i, b) + cell.bias_ih()(i, 0) + gh(i, b) + cell.bias_hh()(i, 0));
      const double z = Sigmoid(gi(H + i, b) + cell.bias_ih()(H + i, 0) + gh(H + i, b) +
                               cell.bias_hh()(H + i, 0));
      const double n = std::tanh(gi(2 * H + i, b) + cell.bias_ih()(2 * H + i, 0) +
                                 r * (gh(2 * H + i, b) + cell.bias_hh()(2 * H + i, 0)));
      out(i, b) = (1 - z) * n + z * h(i, b);
    }
  }
  return out;
}

TEST(GruCellTest, StepFollowsTorchEquations) {
  std::mt19937_64 rng(1);
  GruCell cell(3, 4, rng);
  const Matrix x = RandomMatrix(3, 5, rng);
  const Matrix h = RandomMatrix(4, 5, rng);
  const Matrix ref = ReferenceStep(cell, x, h);
  Matrix h_step = h;
  cell.Step(x, h_step);
  EXPECT_LT((h_step - ref).cwiseAbs().maxCoeff(), 1e-12);
  const Matrix seq = cell.ForwardSequence(x, 1, h);
  EXPECT_LT((seq - ref).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(GruCellTest, InitializationBoundIsOneOverSqrtHidden) {
  std::mt19937_64 rng(2);
  GruCell cell(10, 16, rng);
  for (const Param& p : cell.Parameters()) {
    EXPECT_LE(p.value->cwiseAbs().maxCoeff(), 0.25) << p.name;
    EXPECT_GT(p.value->cwiseAbs().maxCoeff(), 0.2) << p.name;
  }
  EXPECT_EQ(cell.weight_ih().rows(), 48);
  EXPECT_EQ(cell.weight_hh().cols(), 16);
}

// Central differences of loss() with respect to every entry of m.
Matrix NumericGradient(Matrix& m, const std::function<double()>& loss, double h = 1e-6) {
  Matrix g(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    const double v = m.data()[i];
    m.data()[i] = v + h;
    const double lp = loss();
    m.data()[i] = v - h;
    const double lm = loss();
    m.data()[i] = v;
    g.data()[i] = (lp - lm) / (2 * h);
  }
  return g;
}

TEST(GruCellTest, OneStepGradientsMatchFiniteDifferences) {
  std::mt19937_64 rng(3);
  GruCell cell(3, 4, rng);
  Matrix x = RandomMatrix(3, 2, rng);
  Matrix h0 = RandomMatrix(4, 2, rng);
  const Matrix r = RandomMatrix(4, 2, rng);
  auto loss = [&] { return Matrix(cell.ForwardSequence(x, 1, h0)).cwiseProduct(r).sum(); };
  cell.ZeroGrad();
  loss();
  const Matrix grad_x = cell.Backward(r);
  const Matrix grad_h0 = cell.grad_h0();
  EXPECT_LT(RelError(grad_x, NumericGradient(x, loss)), 1e-7);
  EXPECT_LT(RelError(grad_h0, NumericGradient(h0, loss)), 1e-7);
  for (Param& p : cell.Parameters()) {
    EXPECT_LT(RelError(*p.grad, NumericGradient(*p.value, loss)), 1e-7) << p.name;
    EXPECT_GT(p.grad->norm(), 0.0) << p.name;
  }
}

// L = sum_t <R_t, y_t> + <R_final, h_T> over T steps of a 2-layer GRU.
struct SequenceProblem {
  static constexpr int kIn = 3, kHidden = 4, kLayers = 2, kSteps = 4, kBatch = 2;
  std::mt19937_64 rng{4};
  Gru gru{kIn, kHidden, kLayers, rng};
  Matrix x = RandomMatrix(kIn, kSteps* kBatch, rng);
  Matrix h0 = RandomMatrix(kLayers * kHidden, kBatch, rng, 0.5);
  Matrix r = RandomMatrix(kHidden, kSteps* kBatch, rng);
  Matrix r_final = RandomMatrix(kLayers * kHidden, kBatch, rng);

  double Loss() {
    const double seq = Matrix(gru.ForwardSequence(x, kSteps, h0)).cwiseProduct(r).sum();
    return seq + gru.final_state().cwiseProduct(r_final).sum();
  }
};

TEST(GruTest, BackpropagationThroughTimeMatchesFiniteDifferences) {
  SequenceProblem p;
  p.gru.ZeroGrad();
  p.Loss();
  const Matrix grad_x = p.gru.Backward(p.r, &p.r_final);
  const Matrix grad_h0 = p.gru.grad_h0();
  auto loss = [&] { return p.Loss(); };
  EXPECT_LT(RelError(grad_x, NumericGradient(p.x, loss)), 1e-7);
  EXPECT_LT(RelError(grad_h0, NumericGradient(p.h0, loss)), 1e-7);
  // Every step's input gets a gradient, also the first (through the recurrence).
  for (int t = 0; t < SequenceProblem::kSteps; ++t) {
    EXPECT_GT(grad_x.middleCols(t * SequenceProblem::kBatch, SequenceProblem::kBatch).norm(), 0);
  }
  std::vector<Param> params = p.gru.Parameters();
  ASSERT_EQ(params.size(), 8u);
  EXPECT_EQ(params[0].name, "weight_ih_l0");
  EXPECT_EQ(params[7].name, "bias_hh_l1");
  for (Param& q : params) {
    EXPECT_LT(RelError(*q.grad, NumericGradient(*q.value, loss)), 1e-7) << q.name;
    EXPECT_GT(q.grad->norm(), 0.0) << q.name;
  }
}

TEST(GruTest, StepwiseTrainingPassEqualsWholeSequence) {
  SequenceProblem p;
  const int B = SequenceProblem::kBatch;
  const Matrix seq_out = p.gru.ForwardSequence(p.x, SequenceProblem::kSteps, p.h0);
  p.gru.ZeroGrad();
  const Matrix seq_grad_x = p.gru.Backward(p.r);
  const Matrix seq_grad_w = *p.gru.Parameters()[1].grad;

  p.gru.Begin(SequenceProblem::kSteps, p.h0);
  Matrix step_out(SequenceProblem::kHidden, SequenceProblem::kSteps * B);
  for (int t = 0; t < SequenceProblem::kSteps; ++t) {
    step_out.middleCols(t * B, B) = p.gru.ForwardStep(t, p.x.middleCols(t * B, B));
  }
  EXPECT_LT((step_out - seq_out).cwiseAbs().maxCoeff(), 1e-12);
  p.gru.ZeroGrad();
  const Matrix step_grad_x = p.gru.Backward(p.r);
  EXPECT_LT((step_grad_x - seq_grad_x).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((*p.gru.Parameters()[1].grad - seq_grad_w).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(GruTest, InferenceStepCarriesStateAndResetsColumns) {
  SequenceProblem p;
  const int B = SequenceProblem::kBatch, H = SequenceProblem::kHidden;
  const Matrix seq_out = p.gru.ForwardSequence(p.x, SequenceProblem::kSteps, p.h0);
  Matrix state = p.h0;  // (L*H x B)
  for (int t = 0; t < SequenceProblem::kSteps; ++t) {
    const Matrix top = p.gru.Step(p.x.middleCols(t * B, B), &state);
    EXPECT_LT((top - seq_out.middleCols(t * B, B)).cwiseAbs().maxCoeff(), 1e-12) << t;
  }
  EXPECT_LT((state - p.gru.final_state()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(state.rows(), 2 * H);

  // Zeroing column 1 (its episode ended) makes it continue like a fresh zero state.
  state.col(1).setZero();
  Matrix fresh = Matrix::Zero(2 * H, 1);
  const Matrix x = RandomMatrix(SequenceProblem::kIn, B, p.rng);
  const Matrix both = p.gru.Step(x, &state);
  const Matrix alone = p.gru.Step(x.col(1), &fresh);
  EXPECT_LT((both.col(1) - alone.col(0)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(GruTest, RejectsWrongShapes) {
  std::mt19937_64 rng(5);
  Gru gru(3, 4, 2, rng);
  EXPECT_THROW(gru.ForwardSequence(Matrix::Zero(3, 6), 3, Matrix::Zero(4, 2)),
               std::invalid_argument);
  EXPECT_THROW(gru.ForwardSequence(Matrix::Zero(2, 6), 3, Matrix::Zero(8, 2)),
               std::invalid_argument);
  Matrix state = Matrix::Zero(8, 2);
  EXPECT_THROW(gru.Step(Matrix::Zero(3, 3), &state), std::invalid_argument);
  EXPECT_THROW(Gru(3, 4, 0, rng), std::invalid_argument);
}

}  // namespace
}  // namespace hmloco::nn
