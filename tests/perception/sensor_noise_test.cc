// Noise models: each against its statistics (mean, std, shares) with tolerances of several
// standard errors, plus determinism per seed and what must stay untouched.
#include "perception/sensor_noise.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hmloco {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Stats {
  double mean = 0.0, std = 0.0;
};

Stats Measure(const Eigen::MatrixXf& noisy, double truth) {
  const Eigen::ArrayXd e = (noisy.array().cast<double>() - truth).reshaped();
  Stats s;
  s.mean = e.mean();
  s.std = std::sqrt((e - s.mean).square().mean());
  return s;
}

TEST(DepthNoise, GaussianHasConfiguredStd) {
  Rng rng(1);
  Eigen::MatrixXf depth = Eigen::MatrixXf::Constant(120, 160, 1.5f);
  AddGaussianDepthNoise(0.01, 3.0, rng, &depth);
  const Stats s = Measure(depth, 1.5);
  const double n = 120 * 160;
  EXPECT_NEAR(s.mean, 0.0, 4 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(s.std, 0.01, 4 * 0.01 / std::sqrt(2 * n));
}

TEST(DepthNoise, StereoStdGrowsWithDepthSquared) {
  DepthNoiseConfig c;
  // f = 320 / tan(37.5 deg) = 417.0 px; RMS at 1 m = 0.08 / (417.0 * 0.05) = 3.84 mm.
  EXPECT_NEAR(StereoFocalPixels(c), 320.0 / std::tan(37.5 * kDeg), 1e-9);
  EXPECT_NEAR(StereoDepthStd(1.0, c), 0.08 / (417.0255 * 0.05), 1e-6);
  EXPECT_NEAR(StereoDepthStd(2.0, c) / StereoDepthStd(1.0, c), 4.0, 1e-12);
  for (double z : {0.8, 2.5}) {
    Rng rng(2);
    Eigen::MatrixXf depth = Eigen::MatrixXf::Constant(120, 160, static_cast<float>(z));
    AddStereoDepthNoise(c, 3.0, rng, &depth);
    const Stats s = Measure(depth, z);
    const double sigma = StereoDepthStd(z, c), n = 120 * 160;
    EXPECT_NEAR(s.mean, 0.0, 4 * sigma / std::sqrt(n)) << z;
    EXPECT_NEAR(s.std, sigma, 4 * sigma / std::sqrt(2 * n)) << z;
  }
}

TEST(DepthNoise, InvalidAndMaxRangePixelsUntouchedAndSeedDeterministic) {
  DepthNoiseConfig c;
  c.occlusion_max_share = 0.0;
  c.edge_dropout_prob = 0.0;
  DepthNoiseModel model(c, 120, 160, 3.0);
  Eigen::MatrixXf depth = Eigen::MatrixXf::Constant(120, 160, 1.0f);
  depth.col(0).setZero();
  depth.col(1).setConstant(3.0f);
  Eigen::MatrixXf a = depth, b = depth, other = depth;
  Rng r1(5), r2(5), r3(6);
  model.Apply(r1, &a);
  model.Apply(r2, &b);
  model.Apply(r3, &other);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, other);
  EXPECT_EQ(a.col(0), depth.col(0));
  EXPECT_EQ(a.col(1), depth.col(1));
  EXPECT_GT((a.col(2) - depth.col(2)).cwiseAbs().maxCoeff(), 0.0f);
  EXPECT_LE(a.maxCoeff(), 3.0f);
  EXPECT_GE(a.minCoeff(), 0.0f);
}

TEST(DepthNoise, OcclusionMasksCoverUpToTheMaxShare) {
  const double max_share = 0.03;
  Rng rng(3);
  double total = 0.0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    Eigen::MatrixXf depth = Eigen::MatrixXf::Constant(120, 160, 1.0f);
    const int masked = ApplyOcclusionMask(max_share, 4, rng, &depth);
    const int zeros = static_cast<int>((depth.array() == 0.0f).count());
    ASSERT_EQ(masked, zeros);
    const double share = zeros / (120.0 * 160.0);
    ASSERT_LE(share, max_share);
    total += share;
  }
  // share ~ U(0, max) pixels, up to blobs cut by the border: mean max / 2 (std of the mean
  // 0.0087 / sqrt(400) = 0.00043).
  EXPECT_NEAR(total / trials, 0.5 * max_share, 0.0025);
}

TEST(DepthNoise, EdgeDropoutOnlyNextToDepthJumps) {
  Eigen::MatrixXf depth(120, 160);
  depth.leftCols(80).setConstant(1.0f);
  depth.rightCols(80).setConstant(2.0f);
  ByteImage edges;
  FindDepthEdges(depth, 0.05, &edges);
  EXPECT_EQ(edges.cast<int>().sum(), 2 * 120);
  EXPECT_EQ(edges.col(79).cast<int>().sum(), 120);
  EXPECT_EQ(edges.col(80).cast<int>().sum(), 120);
  Rng rng(4);
  int dropped = 0;
  const int trials = 50;
  for (int t = 0; t < trials; ++t) {
    Eigen::MatrixXf d = depth;
    dropped += ApplyEdgeDropout(edges, 0.2, rng, &d);
    for (int c = 0; c < 160; ++c) {
      if (c == 79 || c == 80) continue;
      ASSERT_EQ((d.col(c).array() == 0.0f).count(), 0) << c;
    }
  }
  const double n = 240.0 * trials, p = dropped / n;
  EXPECT_NEAR(p, 0.2, 4 * std::sqrt(0.2 * 0.8 / n));
}

TEST(LidarNoise, RangeNoiseAlongRaysDropoutsAndBlindZone) {
  LidarNoiseConfig c;
  c.range_std = 0.02;
  c.dropout_prob = 0.05;
  LidarNoiseModel model(c);
  const int n = 20000;
  Eigen::Matrix3Xf clean(3, n);
  Rng dirs(9);
  for (int k = 0; k < n; ++k) {
    Eigen::Vector3f v(dirs.Normal(), dirs.Normal(), dirs.Normal());
    clean.col(k) = 5.0f * v.normalized();
  }
  Eigen::Matrix3Xf noisy = clean;
  Rng rng(10);
  const int kept = model.Apply(rng, &noisy, n);
  const double drop = 1.0 - static_cast<double>(kept) / n;
  EXPECT_NEAR(drop, 0.05, 4 * std::sqrt(0.05 * 0.95 / n));
  // Survivors keep their order: match each to the next clean point of the same direction.
  double sum = 0.0, sum2 = 0.0;
  int j = 0;
  for (int k = 0; k < kept; ++k) {
    const Eigen::Vector3f u = noisy.col(k).normalized();
    while (j < n && (clean.col(j).normalized() - u).norm() > 1e-5f) ++j;
    ASSERT_LT(j, n) << "point " << k << " changed direction or order";
    const double e = noisy.col(k).norm() - 5.0;
    sum += e;
    sum2 += e * e;
    ++j;
  }
  const double mean = sum / kept, std = std::sqrt(sum2 / kept - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * 0.02 / std::sqrt(kept));
  EXPECT_NEAR(std, 0.02, 4 * 0.02 / std::sqrt(2.0 * kept));
  // Points at the blind zone's edge: those pushed inside are dropped, none survive below it.
  Eigen::Matrix3Xf edge = Eigen::Matrix3Xf::Zero(3, 1000);
  edge.row(0).setConstant(0.1f);
  LidarNoiseConfig blind;
  blind.dropout_prob = 0.0;
  const int survivors = LidarNoiseModel(blind).Apply(rng, &edge, 1000);
  EXPECT_NEAR(survivors, 500, 4 * std::sqrt(250.0));
  for (int k = 0; k < survivors; ++k) EXPECT_GE(edge(0, k), 0.1f);
}

TEST(LidarNoise, SameSeedSameCloud) {
  LidarNoiseModel model{LidarNoiseConfig{}};
  Eigen::Matrix3Xf a = Eigen::Matrix3Xf::Constant(3, 500, 1.0f), b = a;
  Rng r1(3), r2(3);
  EXPECT_EQ(model.Apply(r1, &a, 500), model.Apply(r2, &b, 500));
  EXPECT_EQ(a, b);
}

TEST(SensorNoise, ConfigErrorsNameThePath) {
  DepthNoiseConfig d;
  d.occlusion_max_share = 1.5;
  try {
    DepthNoiseModel m(d, 4, 4, 3.0);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "sensors.depth_noise.occlusion_max_share");
  }
  LidarNoiseConfig l;
  l.range_std = -1.0;
  try {
    LidarNoiseModel m(l);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "sensors.lidar_noise.range_std");
  }
}

}  // namespace
}  // namespace hmloco
