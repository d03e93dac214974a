// Finite-difference gradient checks (grad_check.h) and shape/caching behaviour of every layer.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "policy/nn/activation.h"
#include "policy/nn/elu.h"
#include "policy/nn/layer_norm.h"
#include "policy/nn/linear.h"
#include "policy/nn/mlp.h"
#include "policy/nn/relu.h"
#include "policy/nn/sequential.h"
#include "policy/nn/tanh.h"
#include "tests/nn/grad_check.h"

namespace hmloco::nn {
namespace {

using testing::ExpectGradientsMatch;
using testing::RandomMatrix;

// Inputs with |x| >= 0.2 so that h = 1e-6 never crosses the kink of ELU/ReLU at 0.
Matrix AwayFromZero(int rows, int cols, std::mt19937_64& rng) {
  Matrix x = RandomMatrix(rows, cols, rng);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    double& v = x.data()[i];
    v = (v >= 0 ? 1 : -1) * (0.2 + std::abs(v));
  }
  return x;
}

// y = x^2 with a deliberately wrong derivative (x instead of 2x): the checker must flag it.
class WrongSquare : public Module {
 public:
  const Matrix& Forward(const Matrix& x) override {
    x_ = x;
    y_ = x.array().square();
    return y_;
  }
  const Matrix& Backward(const Matrix& g) override {
    gx_ = g.cwiseProduct(x_);
    return gx_;
  }
  std::string TypeName() const override { return "WrongSquare"; }

 private:
  Matrix x_, y_, gx_;
};

TEST(GradCheckTest, DetectsAWrongGradient) {
  WrongSquare wrong;
  std::mt19937_64 rng(99);
  const auto errors = testing::CheckGradients(wrong, RandomMatrix(3, 4, rng));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NEAR(errors[0].rel_error, 1.0 / 3.0, 1e-6);  // |x - 2x| / (|x| + |2x|)
}

TEST(LinearTest, ForwardIsWxPlusB) {
  std::mt19937_64 rng(1);
  Linear layer(3, 2, rng);
  layer.weight() << 1, 2, 3, 4, 5, 6;
  layer.bias() << 0.5, -1;
  Matrix x(3, 2);
  x << 1, 0, 0, 1, 1, 2;  // columns (1,0,1) and (0,1,2)
  const Matrix& y = layer.Forward(x);
  ASSERT_EQ(y.rows(), 2);
  ASSERT_EQ(y.cols(), 2);
  EXPECT_DOUBLE_EQ(y(0, 0), 1 + 3 + 0.5);
  EXPECT_DOUBLE_EQ(y(1, 0), 4 + 6 - 1);
  EXPECT_DOUBLE_EQ(y(0, 1), 2 + 6 + 0.5);
  EXPECT_DOUBLE_EQ(y(1, 1), 5 + 12 - 1);
}

TEST(LinearTest, GradientsMatchFiniteDifferences) {
  std::mt19937_64 rng(2);
  Linear layer(5, 4, rng);
  ExpectGradientsMatch(layer, RandomMatrix(5, 3, rng), 1e-7);
}

TEST(LinearTest, DefaultInitIsBoundedAndSeeded) {
  std::mt19937_64 a(3), b(3), c(4);
  Linear la(16, 8, a), lb(16, 8, b), lc(16, 8, c);
  EXPECT_EQ(la.weight(), lb.weight());
  EXPECT_EQ(la.bias(), lb.bias());
  EXPECT_NE(la.weight(), lc.weight());
  EXPECT_LE(la.weight().cwiseAbs().maxCoeff(), 0.25);  // 1 / sqrt(16)
  EXPECT_LE(la.bias().cwiseAbs().maxCoeff(), 0.25);
  EXPECT_GT(la.weight().cwiseAbs().maxCoeff(), 0.15);
}

TEST(LinearTest, BackwardAccumulatesParameterGradients) {
  std::mt19937_64 rng(5);
  Linear layer(3, 2, rng);
  const Matrix x = RandomMatrix(3, 4, rng);
  const Matrix g = RandomMatrix(2, 4, rng);
  layer.ZeroGrad();
  layer.Forward(x);
  layer.Backward(g);
  const Matrix once = layer.weight_grad();
  layer.Backward(g);
  EXPECT_TRUE(layer.weight_grad().isApprox(2 * once));
  EXPECT_TRUE(once.isApprox(g * x.transpose()));
  EXPECT_TRUE(layer.bias_grad().isApprox(2 * g.rowwise().sum()));
}

TEST(LinearTest, DisabledInputGradientKeepsParameterGradients) {
  std::mt19937_64 rng(6);
  Linear layer(3, 2, rng);
  const Matrix x = RandomMatrix(3, 4, rng);
  const Matrix g = RandomMatrix(2, 4, rng);
  layer.set_input_grad_enabled(false);
  layer.ZeroGrad();
  layer.Forward(x);
  EXPECT_EQ(layer.Backward(g).size(), 0);
  EXPECT_TRUE(layer.weight_grad().isApprox(g * x.transpose()));
}

TEST(LinearTest, RejectsWrongInputRows) {
  std::mt19937_64 rng(7);
  Linear layer(3, 2, rng);
  EXPECT_THROW(layer.Forward(Matrix::Zero(4, 1)), std::invalid_argument);
}

TEST(ActivationTest, EluValuesAndGradients) {
  Elu elu;
  Matrix x(1, 3);
  x << -1.0, 0.0, 2.0;
  const Matrix& y = elu.Forward(x);
  EXPECT_NEAR(y(0, 0), std::exp(-1.0) - 1.0, 1e-15);
  EXPECT_EQ(y(0, 1), 0.0);
  EXPECT_EQ(y(0, 2), 2.0);
  std::mt19937_64 rng(8);
  ExpectGradientsMatch(elu, AwayFromZero(4, 5, rng), 1e-7);
  Elu elu_half(0.5);  // alpha != 1 takes the general backward path
  EXPECT_NEAR(elu_half.Forward(x)(0, 0), 0.5 * (std::exp(-1.0) - 1.0), 1e-15);
  ExpectGradientsMatch(elu_half, AwayFromZero(4, 5, rng), 1e-7);
}

TEST(ActivationTest, ReluValuesAndGradients) {
  Relu relu;
  Matrix x(1, 3);
  x << -1.0, 0.5, 2.0;
  const Matrix& y = relu.Forward(x);
  EXPECT_EQ(y(0, 0), 0.0);
  EXPECT_EQ(y(0, 1), 0.5);
  std::mt19937_64 rng(9);
  ExpectGradientsMatch(relu, AwayFromZero(4, 5, rng), 1e-7);
}

TEST(ActivationTest, TanhGradients) {
  Tanh tanh_layer;
  std::mt19937_64 rng(10);
  ExpectGradientsMatch(tanh_layer, RandomMatrix(4, 5, rng), 1e-7);
}

TEST(ActivationTest, FactoryNamesAndUnknownName) {
  EXPECT_EQ(MakeActivation("elu")->TypeName(), "ELU");
  EXPECT_EQ(MakeActivation("relu")->TypeName(), "ReLU");
  EXPECT_EQ(MakeActivation("tanh")->TypeName(), "Tanh");
  EXPECT_EQ(MakeActivation("identity"), nullptr);
  try {
    MakeActivation("swish");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'swish'"), std::string::npos) << e.what();
  }
}

TEST(LayerNormTest, NormalizesEachColumn) {
  LayerNorm norm(4, 0.0);
  Matrix x(4, 2);
  x << 1, 10, 2, 10, 3, 10, 4, 14;  // column 0: 1..4, column 1: 10,10,10,14
  const Matrix& y = norm.Forward(x);
  for (int c = 0; c < 2; ++c) {
    EXPECT_NEAR(y.col(c).mean(), 0.0, 1e-12);
    EXPECT_NEAR(y.col(c).squaredNorm() / 4, 1.0, 1e-12);
  }
  // Column 0: mean 2.5, var 1.25.
  EXPECT_NEAR(y(0, 0), -1.5 / std::sqrt(1.25), 1e-12);
}

TEST(LayerNormTest, GradientsMatchFiniteDifferences) {
  std::mt19937_64 rng(11);
  LayerNorm norm(6);
  // Non-trivial gain and bias so their gradients and the gain path of dx are exercised.
  norm.gain() = RandomMatrix(6, 1, rng) + Matrix::Ones(6, 1);
  norm.bias() = RandomMatrix(6, 1, rng);
  // Columns with different means and scales, one with a small spread (eps matters there).
  Matrix x = RandomMatrix(6, 4, rng);
  x.col(1) = 3 * x.col(1).array() + 5;
  x.col(2) *= 0.01;
  ExpectGradientsMatch(norm, x, 1e-6);
}

TEST(SequentialTest, ChainsAndPrefixesNames) {
  std::mt19937_64 rng(12);
  Sequential seq;
  seq.Emplace<Linear>(3, 4, rng);
  seq.Emplace<Tanh>();
  seq.Emplace<LayerNorm>(4);
  seq.Emplace<Linear>(4, 2, rng);
  const auto params = seq.Parameters();
  ASSERT_EQ(params.size(), 6u);
  EXPECT_EQ(params[0].name, "0.weight");
  EXPECT_EQ(params[1].name, "0.bias");
  EXPECT_EQ(params[2].name, "2.weight");
  EXPECT_EQ(params[5].name, "3.bias");
  ExpectGradientsMatch(seq, RandomMatrix(3, 5, rng), 1e-6);
}

TEST(SequentialTest, EmptyIsIdentity) {
  Sequential seq;
  Matrix x = Matrix::Constant(2, 3, 1.5);
  EXPECT_EQ(seq.Forward(x), x);
  EXPECT_EQ(seq.Backward(x), x);
}

TEST(MlpTest, LayoutNamesAndGradients) {
  std::mt19937_64 rng(13);
  Mlp mlp(5, {8, 6}, 3, "elu", rng);
  EXPECT_EQ(mlp.size(), 5);  // Linear ELU Linear ELU Linear
  EXPECT_EQ(mlp.linear_layers().size(), 3u);
  EXPECT_EQ(mlp.in_dim(), 5);
  EXPECT_EQ(mlp.out_dim(), 3);
  const auto params = mlp.Parameters();
  ASSERT_EQ(params.size(), 6u);
  EXPECT_EQ(params[2].name, "2.weight");
  EXPECT_EQ(params[4].name, "4.weight");
  EXPECT_EQ(params[4].value->rows(), 3);
  EXPECT_EQ(params[4].value->cols(), 6);
  // ELU is C1 but not C2 at 0: random pre-activations stay away from 0 by more than h with
  // overwhelming probability, so the smooth bound holds.
  ExpectGradientsMatch(mlp, RandomMatrix(5, 4, rng), 1e-6);
}

TEST(MlpTest, TanhAndIdentity) {
  std::mt19937_64 rng(14);
  Mlp tanh_mlp(4, {7}, 2, "tanh", rng);
  ExpectGradientsMatch(tanh_mlp, RandomMatrix(4, 3, rng), 1e-6);
  Mlp linear_mlp(4, {7, 5}, 2, "identity", rng);
  EXPECT_EQ(linear_mlp.size(), 3);
  EXPECT_EQ(linear_mlp.Parameters()[2].name, "1.weight");
  ExpectGradientsMatch(linear_mlp, RandomMatrix(4, 3, rng), 1e-7);
}

TEST(MlpTest, RejectsUnknownActivationAndBadSizes) {
  std::mt19937_64 rng(15);
  try {
    Mlp mlp(4, {8}, 2, "gelu", rng);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gelu"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Mlp(4, {0}, 2, "elu", rng), std::invalid_argument);
}

TEST(MlpTest, BackwardReusesBuffersForTheSameBatch) {
  std::mt19937_64 rng(16);
  Mlp mlp(6, {8, 8}, 3, "elu", rng);
  const Matrix x = RandomMatrix(6, 10, rng);
  const Matrix g = RandomMatrix(3, 10, rng);
  const Matrix* y1 = &mlp.Forward(x);
  const Scalar* y_data = y1->data();
  const Scalar* gx_data = mlp.Backward(g).data();
  const Matrix* y2 = &mlp.Forward(x);
  EXPECT_EQ(y2, y1);
  EXPECT_EQ(y2->data(), y_data);
  EXPECT_EQ(mlp.Backward(g).data(), gx_data);
}

}  // namespace
}  // namespace hmloco::nn
