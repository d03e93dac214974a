// Orthogonal initialization: orthonormal rows/columns scaled by the gain, zero bias, seeded.
#include "policy/nn/init.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "policy/nn/linear.h"
#include "policy/nn/mlp.h"

namespace hmloco::nn {
namespace {

TEST(InitTest, OrthogonalRowsWhenWide) {
  std::mt19937_64 rng(1);
  Linear layer(16, 8, rng);  // weight (8 x 16)
  InitOrthogonal(layer, std::sqrt(2.0), rng);
  const Matrix wwt = layer.weight() * layer.weight().transpose();
  EXPECT_TRUE(wwt.isApprox(2.0 * Matrix::Identity(8, 8), 1e-12)) << wwt;
  EXPECT_EQ(layer.bias(), Matrix::Zero(8, 1));
}

TEST(InitTest, OrthogonalColumnsWhenTall) {
  std::mt19937_64 rng(2);
  Linear layer(5, 12, rng);  // weight (12 x 5)
  InitOrthogonal(layer, 0.5, rng);
  const Matrix wtw = layer.weight().transpose() * layer.weight();
  EXPECT_TRUE(wtw.isApprox(0.25 * Matrix::Identity(5, 5), 1e-12)) << wtw;
}

TEST(InitTest, SquareIsOrthogonalAndSeeded) {
  std::mt19937_64 a(3), b(3), c(4);
  Matrix wa(6, 6), wb(6, 6), wc(6, 6);
  FillOrthogonal(wa, 1.0, a);
  FillOrthogonal(wb, 1.0, b);
  FillOrthogonal(wc, 1.0, c);
  EXPECT_EQ(wa, wb);
  EXPECT_FALSE(wa.isApprox(wc));
  EXPECT_TRUE((wa * wa.transpose()).isApprox(Matrix::Identity(6, 6), 1e-12));
  EXPECT_TRUE((wa.transpose() * wa).isApprox(Matrix::Identity(6, 6), 1e-12));
}

TEST(InitTest, MlpInitUsesHiddenAndOutputGains) {
  std::mt19937_64 rng(5);
  Mlp mlp(10, {32, 16}, 4, "elu", rng);
  mlp.InitOrthogonal(std::sqrt(2.0), 0.01, rng);
  const auto& layers = mlp.linear_layers();
  const Matrix& w0 = layers[0]->weight();  // (32 x 10): orthonormal columns
  EXPECT_TRUE((w0.transpose() * w0).isApprox(2.0 * Matrix::Identity(10, 10), 1e-12));
  const Matrix& w2 = layers[2]->weight();  // (4 x 16): orthonormal rows
  EXPECT_TRUE((w2 * w2.transpose()).isApprox(1e-4 * Matrix::Identity(4, 4), 1e-12));
  for (const Linear* l : layers) EXPECT_EQ(l->bias().norm(), 0.0);
}

}  // namespace
}  // namespace hmloco::nn
