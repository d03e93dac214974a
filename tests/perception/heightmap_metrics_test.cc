// HeightmapMetrics against hand-computed cases: MAE, RMSE, bias, P95 (nearest rank, histogram
// and beyond it), within-k shares, the edge band of a hand-built step, per-terrain MAE, time bins
// (bin edges belong to the upper bin), the per-cell map, and size errors.
#include "perception/eds/evaluation/heightmap_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace hmloco::eds {
namespace {

HeightmapMetricsOptions Grid(int nx, int ny) {
  HeightmapMetricsOptions o;
  o.grid.nx = nx;
  o.grid.ny = ny;
  return o;
}

Eigen::VectorXf Vec(const std::vector<float>& v) {
  return Eigen::Map<const Eigen::VectorXf>(v.data(), static_cast<Eigen::Index>(v.size()));
}

TEST(HeightmapMetrics, SingleFrameStatisticsMatchHandComputation) {
  HeightmapMetrics m(Grid(3, 2));
  // |error| (cm) 0.5, 1.5, 3, 0, 10, 0.2 on flat ground (no edge band).
  const Eigen::VectorXf target = Eigen::VectorXf::Constant(6, 0.2f);
  const Eigen::VectorXf pred = target + Vec({0.005f, -0.015f, 0.03f, 0.0f, 0.1f, -0.002f});
  m.Add(pred, target, 0, 0.0);
  const HeightmapMetricsSummary s = m.Summary();
  EXPECT_EQ(s.frames, 1);
  EXPECT_EQ(s.cells, 6);
  EXPECT_NEAR(s.mae_cm, 15.2 / 6, 1e-4);
  EXPECT_NEAR(s.rmse_cm, std::sqrt((0.25 + 2.25 + 9 + 0 + 100 + 0.04) / 6), 1e-4);
  EXPECT_NEAR(s.bias_cm, (0.5 - 1.5 + 3 + 0 + 10 - 0.2) / 6, 1e-4);
  EXPECT_NEAR(s.p95_cm, 10.0, 2e-3);  // rank ceil(0.95 * 6) = 6: the largest
  EXPECT_DOUBLE_EQ(s.within_1cm, 3.0 / 6);
  EXPECT_DOUBLE_EQ(s.within_2cm, 4.0 / 6);
  EXPECT_DOUBLE_EQ(s.within_5cm, 5.0 / 6);
  EXPECT_EQ(s.edge_cells, 0);
  EXPECT_EQ(s.edge_mae_cm, 0.0);
  EXPECT_NEAR(m.mae_cm(), s.mae_cm, 1e-12);
}

TEST(HeightmapMetrics, P95IsTheNearestRank) {
  // 100 cells with |error| = 0, 0.1, ..., 9.9 cm: the 95th smallest is 9.4 cm.
  HeightmapMetrics m(Grid(10, 10));
  Eigen::VectorXf pred(100);
  for (int i = 0; i < 100; ++i) pred[i] = (i % 2 ? -1.0f : 1.0f) * i * 0.001f;
  m.Add(pred, Eigen::VectorXf::Zero(100), 0, 0.0);
  EXPECT_NEAR(m.Summary().p95_cm, 9.4, 2e-3);

  // Beyond the 50 cm histogram the values are exact: rank ceil(0.95 * 2) = 2 of {60, 80} cm.
  HeightmapMetrics big(Grid(2, 1));
  big.Add(Vec({0.6f, -0.8f}), Eigen::VectorXf::Zero(2), 0, 0.0);
  EXPECT_NEAR(big.Summary().p95_cm, 80.0, 1e-4);
  // Ranks that fall in the histogram while larger values overflow.
  HeightmapMetrics mixed(Grid(20, 1));
  Eigen::VectorXf e = Eigen::VectorXf::Constant(20, 0.01f);
  e[19] = 0.9f;  // the 20th; rank ceil(19) = 19 is a 1 cm cell
  mixed.Add(e, Eigen::VectorXf::Zero(20), 0, 0.0);
  EXPECT_NEAR(mixed.Summary().p95_cm, 1.0, 2e-3);
}

// 4 x 3 grid, index iy * 4 + ix: heights along ix 0, 0.04, 0.14, 0.14 (a 4 cm rise, then a
// 10 cm step between ix 1 and 2), and cell (ix 3, iy 2) raised to 0.25 m.
Eigen::VectorXf StepTarget() {
  Eigen::VectorXf t(12);
  const float row[4] = {0.0f, 0.04f, 0.14f, 0.14f};
  for (int iy = 0; iy < 3; ++iy) {
    for (int ix = 0; ix < 4; ++ix) t[iy * 4 + ix] = row[ix];
  }
  t[2 * 4 + 3] = 0.25f;
  return t;
}

TEST(HeightmapMetrics, EdgeBandOfAHandBuiltStep) {
  const std::vector<uint8_t> band = HeightmapMetrics::EdgeBand(StepTarget(), 4, 3, 0.05);
  // The 10 cm step marks ix 1 and 2 in every row (the 4 cm rise does not); the raised cell marks
  // itself, its rear neighbour (2, 2) (already in) and its right neighbour (3, 1).
  const std::vector<uint8_t> expected = {0, 1, 1, 0,   // iy 0
                                         0, 1, 1, 1,   // iy 1
                                         0, 1, 1, 1};  // iy 2
  EXPECT_EQ(band, expected);

  HeightmapMetrics m(Grid(4, 3));
  Eigen::VectorXf error(12);
  for (int i = 0; i < 12; ++i) error[i] = 0.01f * (i + 1);  // |error| = i + 1 cm
  m.Add(StepTarget() + error, StepTarget(), 0, 0.0);
  const HeightmapMetricsSummary s = m.Summary();
  EXPECT_EQ(s.edge_cells, 8);
  EXPECT_NEAR(s.edge_share, 8.0 / 12, 1e-12);
  // Band indices 1, 2, 5, 6, 7, 9, 10, 11: errors 2 + 3 + 6 + 7 + 8 + 10 + 11 + 12 = 59 cm.
  EXPECT_NEAR(s.edge_mae_cm, 59.0 / 8, 1e-4);
  EXPECT_NEAR(s.mae_cm, 78.0 / 12, 1e-4);
}

TEST(HeightmapMetrics, PerTerrainTimeBinsAndCellMap) {
  HeightmapMetricsOptions o = Grid(2, 1);
  o.terrain_names = {"flat", "stairs_up"};
  HeightmapMetrics m(o);
  const Eigen::VectorXf zero = Eigen::VectorXf::Zero(2);
  // Frame errors (cm, both cells): 1 flat t 0.2, 3 stairs_up t 0.7, 2 flat t 5, 4 type 5 at
  // t 3.2 (a bin edge: the upper bin).
  m.Add(Eigen::VectorXf::Constant(2, 0.01f), zero, 0, 0.2);
  m.Add(Eigen::VectorXf::Constant(2, -0.03f), zero, 1, 0.7);
  m.Add(Eigen::VectorXf::Constant(2, 0.02f), zero, 0, 5.0);
  m.Add(Vec({0.04f, -0.04f}), zero, 5, 3.2);
  const HeightmapMetricsSummary s = m.Summary();
  EXPECT_EQ(s.frames, 4);
  EXPECT_NEAR(s.mae_cm, 2.5, 1e-5);
  ASSERT_EQ(s.per_terrain.size(), 3u);
  EXPECT_EQ(s.per_terrain[0].name, "flat");
  EXPECT_NEAR(s.per_terrain[0].mae_cm, 1.5, 1e-5);
  EXPECT_EQ(s.per_terrain[0].frames, 2);
  EXPECT_EQ(s.per_terrain[1].name, "stairs_up");
  EXPECT_NEAR(s.per_terrain[1].mae_cm, 3.0, 1e-5);
  EXPECT_EQ(s.per_terrain[2].name, "type_5");
  EXPECT_NEAR(s.per_terrain[2].mae_cm, 4.0, 1e-5);

  ASSERT_EQ(s.by_time.size(), 5u);
  const double expected_mae[5] = {1.0, 3.0, 0.0, 0.0, 3.0};
  const int64_t expected_frames[5] = {1, 1, 0, 0, 2};
  const double t_min[5] = {0.0, 0.5, 1.0, 2.0, 3.2};
  for (int b = 0; b < 5; ++b) {
    EXPECT_EQ(s.by_time[b].t_min, t_min[b]) << b;
    EXPECT_NEAR(s.by_time[b].mae_cm, expected_mae[b], 1e-5) << b;
    EXPECT_EQ(s.by_time[b].frames, expected_frames[b]) << b;
  }
  EXPECT_EQ(s.by_time[3].t_max, 3.2);
  EXPECT_TRUE(std::isinf(s.by_time[4].t_max));

  // Cell 0 errors 1, -3, 2, 4; cell 1: 1, -3, 2, -4.
  EXPECT_NEAR(s.cell_mae_cm[0], 2.5, 1e-5);
  EXPECT_NEAR(s.cell_mae_cm[1], 2.5, 1e-5);
  EXPECT_NEAR(s.cell_bias_cm[0], 1.0, 1e-5);
  EXPECT_NEAR(s.cell_bias_cm[1], -1.0, 1e-5);

  m.Clear();
  EXPECT_EQ(m.Summary().frames, 0);
  EXPECT_EQ(m.Summary().mae_cm, 0.0);
}

TEST(HeightmapMetrics, WrongSizesAndBinsThrow) {
  HeightmapMetrics m(Grid(3, 2));
  EXPECT_THROW(m.Add(Eigen::VectorXf::Zero(5), Eigen::VectorXf::Zero(6), 0, 0.0),
               std::invalid_argument);
  HeightmapMetricsOptions o = Grid(3, 2);
  o.time_bin_edges = {0.0, 1.0, 1.0};
  EXPECT_THROW(HeightmapMetrics{o}, std::invalid_argument);
  EXPECT_THROW(HeightmapMetrics{Grid(0, 2)}, std::invalid_argument);
}

}  // namespace
}  // namespace hmloco::eds
