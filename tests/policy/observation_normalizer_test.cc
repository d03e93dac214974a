// The running normalizer: batched (Chan) merges equal the statistics of all the data at once.
#include "policy/observation_normalizer.h"

#include <gtest/gtest.h>

#include <random>

namespace hmloco {
namespace {

Eigen::MatrixXf RandomData(int dim, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal;
  Eigen::MatrixXf x(dim, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < dim; ++i) x(i, j) = 3.0f * i + (1.0f + i) * normal(rng) + 100.0f * (i == 2);
  }
  return x;
}

TEST(ObservationNormalizerTest, BatchedUpdatesEqualFullDataMeanAndVariance) {
  const Eigen::MatrixXf x = RandomData(3, 1000, 1);
  ObservationNormalizer norm(3);
  // Uneven batches, including a single column.
  const int sizes[] = {1, 17, 300, 182, 500};
  int start = 0;
  for (int s : sizes) {
    norm.Update(x.middleCols(start, s));
    start += s;
  }
  ASSERT_EQ(start, 1000);
  const Eigen::MatrixXd xd = x.cast<double>();
  const Eigen::VectorXd mean = xd.rowwise().mean();
  const Eigen::VectorXd var = (xd.colwise() - mean).array().square().rowwise().mean();
  EXPECT_DOUBLE_EQ(norm.count(), 1000.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(norm.mean()[i], mean[i], 1e-9 * (1 + std::abs(mean[i])));
    EXPECT_NEAR(norm.var()[i], var[i], 1e-9 * var[i]);
  }
}

TEST(ObservationNormalizerTest, NormalizesAndClips) {
  ObservationNormalizer norm(2, /*epsilon=*/0.0, /*clip=*/2.0);
  Eigen::MatrixXf batch(2, 4);
  batch << 1, 3, 1, 3,  // mean 2, var 1
      0, 0, 10, 10;     // mean 5, var 25
  norm.Update(batch);
  Eigen::MatrixXf x(2, 2), out;
  x << 3, 12, 5, 15;
  norm.Normalize(x, &out);
  EXPECT_FLOAT_EQ(out(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(out(0, 1), 2.0f);  // 10 clipped to 2
  EXPECT_FLOAT_EQ(out(1, 0), 0.0f);
  EXPECT_FLOAT_EQ(out(1, 1), 2.0f);
  // In place.
  norm.Normalize(x, &x);
  EXPECT_TRUE(x.isApprox(out));
}

TEST(ObservationNormalizerTest, StateRoundTripAndErrors) {
  ObservationNormalizer a(3);
  a.Update(RandomData(3, 50, 2));
  ObservationNormalizer b(3);
  b.SetState(a.mean(), a.var(), a.count());
  const Eigen::MatrixXf x = RandomData(3, 5, 3);
  Eigen::MatrixXf ya, yb;
  a.Normalize(x, &ya);
  b.Normalize(x, &yb);
  EXPECT_EQ(ya, yb);
  EXPECT_THROW(b.SetState(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2), 1.0),
               std::invalid_argument);
  EXPECT_THROW(b.Update(Eigen::MatrixXf::Zero(2, 4)), std::invalid_argument);
}

}  // namespace
}  // namespace hmloco
