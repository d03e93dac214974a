// Range image projection and filters: pixel layout (seam behind, forward in the centre, row 0 on
// top), analytic floor ranges, a box edge's columns, filling that never touches measured pixels,
// clipping, and the filters on known patches.
#include "perception/lidar_projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "envs/scene.h"
#include "envs/sensors/lidar.h"
#include "envs/sensors/terrain_grid.h"
#include "perception/image_filters.h"
#include "perception/sensor_noise.h"
#include "tests/envs/env_test_config.h"

namespace hmloco {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3f Dir(double az_deg, double el_deg, double range) {
  const double az = az_deg * kDeg, el = el_deg * kDeg;
  return Eigen::Vector3f(range * std::cos(el) * std::cos(az), range * std::cos(el) * std::sin(az),
                         range * std::sin(el));
}

RangeImageConfig Unfiltered() {
  RangeImageConfig c;
  c.row_gap_fill = false;
  c.nearest_fill = false;
  return c;
}

const Eigen::Matrix3d kIdentity = Eigen::Matrix3d::Identity();

TEST(RangeImageProjector, PixelLayoutSeamAndCentre) {
  RangeImageProjector p(Unfiltered());
  int row, col;
  ASSERT_TRUE(p.PixelOf(Dir(179.9, 0, 1).x(), Dir(179.9, 0, 1).y(), 0, &row, &col));
  EXPECT_EQ(col, 0);
  ASSERT_TRUE(p.PixelOf(Dir(-179.9, 0, 1).x(), Dir(-179.9, 0, 1).y(), 0, &row, &col));
  EXPECT_EQ(col, 275);
  ASSERT_TRUE(p.PixelOf(1, 1e-4, 0, &row, &col));  // forward, slightly left
  EXPECT_EQ(col, 137);
  ASSERT_TRUE(p.PixelOf(1, -1e-4, 0, &row, &col));  // forward, slightly right
  EXPECT_EQ(col, 138);
  ASSERT_TRUE(p.PixelOf(0, 1, 0, &row, &col));  // left (+90 deg) in the left half
  EXPECT_EQ(col, 69);
  // Rows: 0 = top (7 deg), 39 = bottom (-52 deg); outside the band is dropped.
  const Eigen::Vector3f top = Dir(0, 6.9, 1), bottom = Dir(0, -51.9, 1);
  ASSERT_TRUE(p.PixelOf(top.x(), top.y(), top.z(), &row, &col));
  EXPECT_EQ(row, 0);
  ASSERT_TRUE(p.PixelOf(bottom.x(), bottom.y(), bottom.z(), &row, &col));
  EXPECT_EQ(row, 39);
  const Eigen::Vector3f above = Dir(0, 7.1, 1), below = Dir(0, -52.1, 1);
  EXPECT_FALSE(p.PixelOf(above.x(), above.y(), above.z(), &row, &col));
  EXPECT_FALSE(p.PixelOf(below.x(), below.y(), below.z(), &row, &col));
  EXPECT_NEAR(p.ColumnAzimuthDeg(0), 180.0 - 0.5 * 360.0 / 276, 1e-12);
  EXPECT_NEAR(p.RowElevationDeg(39), -52.0 + 0.5 * 59.0 / 40, 1e-12);
}

TEST(RangeImageProjector, SeamPointsLandInFirstAndLastColumnsAndGapFillWraps) {
  RangeImageConfig c;
  c.nearest_fill = false;
  RangeImageProjector p(c);
  Eigen::Matrix3Xf pts(3, 2);
  pts.col(0) = Dir(179.9, -20, 1.0);
  pts.col(1) = Dir(-179.9, -20, 2.0);
  p.Project(pts, 2, kIdentity);
  int row, col;
  ASSERT_TRUE(p.PixelOf(pts(0, 0), pts(1, 0), pts(2, 0), &row, &col));
  EXPECT_EQ(p.mask()(row, 0), 1);
  EXPECT_FLOAT_EQ(p.range()(row, 0), 1.0f);
  EXPECT_EQ(p.mask()(row, 275), 1);
  EXPECT_FLOAT_EQ(p.range()(row, 275), 2.0f);
  // Two measured pixels 3 apart across the seam: the two between are interpolated.
  Eigen::Matrix3Xf gap(3, 2);
  gap.col(0) = Dir(p.ColumnAzimuthDeg(1), -20, 1.0);
  gap.col(1) = Dir(p.ColumnAzimuthDeg(274), -20, 2.5);
  p.Project(gap, 2, kIdentity);
  EXPECT_EQ(p.mask()(row, 0), 0);
  EXPECT_EQ(p.mask()(row, 275), 0);
  // Going right from column 274: 275 at 1/3, 0 at 2/3 of the way from 2.5 to 1.0 (the medians
  // keep those values: each has the same two filled neighbours ordered around it).
  EXPECT_NEAR(p.range()(row, 275), 2.0, 1e-5);
  EXPECT_NEAR(p.range()(row, 0), 1.5, 1e-5);
}

TEST(RangeImageProjector, FlatFloorGivesEachRowItsAnalyticRange) {
  const double h = 0.8;
  RangeImageProjector p(Unfiltered());
  // One floor point per pixel centre direction looking down.
  Eigen::Matrix3Xf pts(3, 276 * 40);
  int n = 0;
  for (int row = 0; row < 40; ++row) {
    const double el = p.RowElevationDeg(row);
    if (el >= 0) continue;
    for (int col = 0; col < 276; ++col) {
      pts.col(n++) = Dir(p.ColumnAzimuthDeg(col), el, h / std::sin(-el * kDeg));
    }
  }
  p.Project(pts, n, kIdentity);
  for (int row = 0; row < 40; ++row) {
    const double el = p.RowElevationDeg(row);
    for (int col = 0; col < 276; ++col) {
      if (el >= 0) {
        EXPECT_EQ(p.mask()(row, col), 0);
        EXPECT_FLOAT_EQ(p.range()(row, col), 3.0f);  // empty_value
        continue;
      }
      const double expected = std::clamp(h / std::sin(-el * kDeg), 0.2, 3.0);
      ASSERT_EQ(p.mask()(row, col), 1) << row;
      ASSERT_NEAR(p.range()(row, col), expected, 1e-5) << row << " " << col;
    }
  }
}

TEST(RangeImageProjector, SimulatedLidarOnFloorMatchesRowRangeBounds) {
  // The whole chain: the MID-360 upside down at h over a plane, rotated into the z-up frame.
  const double h = 1.0;
  char error[1000] = "";
  const std::string xml =
      "<mujoco><worldbody><geom name=\"terrain\" type=\"plane\" size=\"0 0 1\"/>"
      "<body name=\"head\" pos=\"0 0 1\"><site name=\"lidar\" quat=\"0 1 0 0\"/></body>"
      "</worldbody></mujoco>";
  const std::string path = ::testing::TempDir() + "hmloco_projection_floor.xml";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(xml.c_str(), f);
  std::fclose(f);
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  ASSERT_TRUE(m) << error;
  MjDataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  auto grid = std::make_shared<TerrainGrid>(m.get(), mj_name2id(m.get(), mjOBJ_GEOM, "terrain"));
  Lidar lidar(m.get(), grid, LidarConfig{});
  Eigen::Matrix3Xf pts;
  const int count = lidar.Scan(d.get(), 0, &pts);
  RangeImageProjector p(Unfiltered());
  p.Project(pts, count, lidar.projection_from_sensor());
  int measured = 0;
  for (int row = 0; row < 40; ++row) {
    // Pixel rows span elevations [top, bottom]; the nearest floor point lies at the steepest one.
    const double top = 7.0 - row * 59.0 / 40, bottom = 7.0 - (row + 1) * 59.0 / 40;
    for (int col = 0; col < 276; ++col) {
      if (!p.mask()(row, col)) continue;
      ++measured;
      ASSERT_LT(bottom, 0.0) << "a looking-up row saw the floor";
      const double lo = std::clamp(h / std::sin(-bottom * kDeg), 0.2, 3.0);
      const double hi = top < 0 ? std::clamp(h / std::sin(-top * kDeg), 0.2, 3.0) : 3.0;
      ASSERT_GE(p.range()(row, col), lo - 1e-4) << row;
      ASSERT_LE(p.range()(row, col), hi + 1e-4) << row;
    }
  }
  EXPECT_GT(measured, 6000);
}

// Lidar::Scan's located_range, as FrameCapture uses it: returns beyond the range image's clip
// that are only certified, not walked, give the same range image and mask as the full walk,
// after the same noise, with the G1 on stairs, rough ground and boxes.
TEST(Lidar, LocatedRangeGivesTheSameRangeImageAsTheFullWalk) {
  const TerrainMap map(testing::MixedTerrainConfig(2, 4.0, 3));
  const MjModelPtr m = BuildSceneModel(RobotConfig{}, SimConfig{}, map);
  MjDataPtr d(mj_makeData(m.get()));
  auto grid = std::make_shared<TerrainGrid>(m.get(), mj_name2id(m.get(), mjOBJ_GEOM, "terrain"));
  Lidar lidar(m.get(), grid, LidarConfig{});
  const RangeImageConfig image;  // filters on, clip at 3 m
  LidarNoiseModel noise{LidarNoiseConfig{}};
  RangeImageProjector full(image), located(image);
  const double located_range = image.max_range + 0.2;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int certified = 0;
  for (int pose = 0; pose < 6; ++pose) {
    const Eigen::Vector2d centre = map.TileCenter(pose % 2, pose % 4);
    d->qpos[0] = centre.x() + 1.5 * u(rng);
    d->qpos[1] = centre.y() + 1.5 * u(rng);
    d->qpos[2] = map.Height(d->qpos[0], d->qpos[1]) + 0.79;
    const double yaw = M_PI * u(rng);
    d->qpos[3] = std::cos(0.5 * yaw), d->qpos[4] = d->qpos[5] = 0.0, d->qpos[6] = std::sin(0.5 * yaw);
    mj_forward(m.get(), d.get());
    Eigen::Matrix3Xf a, b;
    const int na = lidar.Scan(d.get(), pose, &a);
    const int nb = lidar.Scan(d.get(), pose, &b, located_range);
    ASSERT_EQ(na, nb) << "pose " << pose;
    for (int k = 0; k < na; ++k) {
      if (a.col(k) == b.col(k)) continue;
      // Not walked: beyond the located range, returned at it along the same ray.
      ASSERT_GT(a.col(k).norm(), located_range - 1e-4) << "pose " << pose << " point " << k;
      ASSERT_NEAR(b.col(k).norm(), located_range, 1e-4);
      ASSERT_GT(a.col(k).normalized().dot(b.col(k).normalized()), 1.0f - 1e-6f);  // float points
      ++certified;
    }
    Rng noise_a(pose), noise_b(pose);
    const int ka = noise.Apply(noise_a, &a, na), kb = noise.Apply(noise_b, &b, nb);
    ASSERT_EQ(ka, kb);
    full.Project(a, ka, lidar.projection_from_sensor());
    located.Project(b, kb, lidar.projection_from_sensor());
    ASSERT_TRUE(full.range() == located.range()) << "pose " << pose;
    ASSERT_TRUE(full.mask() == located.mask()) << "pose " << pose;
  }
  EXPECT_GT(certified, 6 * 2000);  // the far returns were certified, not walked
}

TEST(RangeImageProjector, BoxEdgeLandsInTheRightColumns) {
  RangeImageProjector p(Unfiltered());
  // A wall x = 1 spanning y in [-0.3, 0.6] (azimuths -16.7 .. 31.0 deg) in front of a background
  // at 2.5 m, sampled densely along one elevation.
  const double y_lo = -0.3, y_hi = 0.6;
  Eigen::Matrix3Xf pts(3, 36000);
  int n = 0;
  for (int i = 0; i < 36000; ++i) {
    const double az = -180.0 + (i + 0.5) * 0.01;
    const double a = az * kDeg;
    const bool on_wall = std::cos(a) > 0 && std::tan(a) >= y_lo && std::tan(a) <= y_hi;
    const double r_h = on_wall ? 1.0 / std::cos(a) : 2.5;  // horizontal distance
    const double el = -10.0 * kDeg;
    pts.col(n++) = Eigen::Vector3f(r_h * std::cos(a), r_h * std::sin(a), r_h * std::tan(el));
  }
  p.Project(pts, n, kIdentity);
  int row, col_left, col_right;
  const Eigen::Vector3f left = Dir(std::atan(y_hi) / kDeg, -10, 1);
  const Eigen::Vector3f right = Dir(std::atan(y_lo) / kDeg, -10, 1);
  ASSERT_TRUE(p.PixelOf(left.x(), left.y(), left.z(), &row, &col_left));
  ASSERT_TRUE(p.PixelOf(right.x(), right.y(), right.z(), &row, &col_right));
  for (int col = 0; col < 276; ++col) {
    const bool wall = col >= col_left && col <= col_right;
    const double r = p.range()(row, col);
    if (wall) {
      EXPECT_LT(r, 1.2) << col;
    } else {
      EXPECT_NEAR(r, 2.5 / std::cos(10 * kDeg), 1e-4) << col;
    }
  }
  // Edge columns from the analytic azimuths: atan(0.6) = 30.96 deg, atan(-0.3) = -16.70 deg.
  EXPECT_EQ(col_left, static_cast<int>((180.0 - 30.96) / 360.0 * 276));
  EXPECT_EQ(col_right, static_cast<int>((180.0 + 16.70) / 360.0 * 276));
}

TEST(RangeImageProjector, NearestWinsClipsAndFillingNeverOverwritesMeasured) {
  RangeImageConfig config;  // both fills on
  RangeImageProjector p(config);
  RangeImageProjector raw(Unfiltered());
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> az(-180, 180), el(-52, 7), r(0.05, 2.9);
  Eigen::Matrix3Xf pts(3, 3000);
  for (int k = 0; k < 3000; ++k) pts.col(k) = Dir(az(rng), el(rng), r(rng));
  p.Project(pts, 3000, kIdentity);
  raw.Project(pts, 3000, kIdentity);
  // Brute-force reference: nearest clipped range per pixel.
  std::map<std::pair<int, int>, float> nearest;
  for (int k = 0; k < 3000; ++k) {
    int row, col;
    if (!p.PixelOf(pts(0, k), pts(1, k), pts(2, k), &row, &col)) continue;
    const float v = std::clamp(pts.col(k).norm(), 0.2f, 3.0f);
    auto [it, inserted] = nearest.emplace(std::make_pair(row, col), v);
    if (!inserted) it->second = std::min(it->second, v);
  }
  int measured = 0;
  for (int row = 0; row < 40; ++row) {
    for (int col = 0; col < 276; ++col) {
      const auto it = nearest.find({row, col});
      ASSERT_EQ(p.mask()(row, col), it != nearest.end() ? 1 : 0);
      EXPECT_EQ(p.mask()(row, col), raw.mask()(row, col));
      if (it == nearest.end()) continue;
      ++measured;
      EXPECT_FLOAT_EQ(p.range()(row, col), it->second);
      EXPECT_FLOAT_EQ(raw.range()(row, col), it->second);
    }
  }
  EXPECT_GT(measured, 1500);
  // Every value lies in the clip range, and the filters filled most of the rest.
  EXPECT_GE(p.range().minCoeff(), 0.2f);
  EXPECT_LE(p.range().maxCoeff(), 3.0f);
  int unmeasured_differs = 0;
  for (Eigen::Index k = 0; k < p.range().size(); ++k) {
    if (!p.mask().data()[k] && p.range().data()[k] != 3.0f) ++unmeasured_differs;
  }
  EXPECT_GT(unmeasured_differs, 5000);
  // Far and near points are clipped.
  Eigen::Matrix3Xf two(3, 2);
  two.col(0) = Dir(10, -20, 10.0);
  two.col(1) = Dir(-100, -30, 0.1);
  raw.Project(two, 2, kIdentity);
  int row, col;
  ASSERT_TRUE(raw.PixelOf(two(0, 0), two(1, 0), two(2, 0), &row, &col));
  EXPECT_FLOAT_EQ(raw.range()(row, col), 3.0f);
  ASSERT_TRUE(raw.PixelOf(two(0, 1), two(1, 1), two(2, 1), &row, &col));
  EXPECT_FLOAT_EQ(raw.range()(row, col), 0.2f);
}

TEST(ImageFilters, MedianOnKnownPatch) {
  Eigen::MatrixXf in(3, 4);
  in << 1, 2, 3, 10,  //
      4, 100, 6, 11,  //
      7, 8, 9, 12;
  const ByteImage all = ByteImage::Ones(3, 4);
  Eigen::MatrixXf out;
  Median3x3(in, all, nullptr, false, &out);
  EXPECT_FLOAT_EQ(out(1, 1), 6.0f);  // 1 2 3 4 6 7 8 9 100: the outlier is gone
  EXPECT_FLOAT_EQ(out(0, 0), 2.0f);  // corner: 1 2 4 100, lower median
  EXPECT_FLOAT_EQ(out(1, 3), 9.0f);  // edge: 3 6 9 10 11 12, lower median
  Median3x3(in, all, nullptr, true, &out);
  EXPECT_FLOAT_EQ(out(1, 3), 7.0f);  // wrapped: column 0 joins, 1 3 4 6 7 9 10 11 12
  // Kept pixels are copied; pixels without a value are copied and left out of the neighbourhoods.
  ByteImage keep = ByteImage::Zero(3, 4);
  keep(1, 1) = 1;
  Median3x3(in, all, &keep, false, &out);
  EXPECT_FLOAT_EQ(out(1, 1), 100.0f);
  ByteImage holes = all;
  holes(1, 1) = 0;
  Median3x3(in, holes, nullptr, false, &out);
  EXPECT_FLOAT_EQ(out(1, 1), 100.0f);
  EXPECT_FLOAT_EQ(out(0, 0), 2.0f);  // 1 2 4
  EXPECT_FLOAT_EQ(out(0, 1), 3.0f);  // 1 2 3 4 6 (100 left out)
}

TEST(ImageFilters, RowGapsInterpolateUpToMaxGap) {
  Eigen::MatrixXf img = Eigen::MatrixXf::Zero(2, 10);
  ByteImage has = ByteImage::Zero(2, 10);
  img(0, 1) = 1.0f;
  img(0, 4) = 2.5f;  // gap of 2: filled
  img(0, 9) = 9.0f;  // gap of 4: too long for max_gap 3
  has(0, 1) = has(0, 4) = has(0, 9) = 1;
  FillRowGaps(3, false, &img, &has);
  EXPECT_FLOAT_EQ(img(0, 2), 1.5f);
  EXPECT_FLOAT_EQ(img(0, 3), 2.0f);
  EXPECT_EQ(has(0, 2), 1);
  for (int c : {0, 5, 6, 7, 8}) EXPECT_EQ(has(0, c), 0) << c;
  // Wrapping: 9 -> 1 across the seam is a gap of 1 (column 0).
  FillRowGaps(3, true, &img, &has);
  EXPECT_EQ(has(0, 0), 1);
  EXPECT_FLOAT_EQ(img(0, 0), 5.0f);
  EXPECT_EQ(has.row(1).sum(), 0);  // an empty row stays empty
}

TEST(ImageFilters, NearestFillWithinDistance) {
  Eigen::MatrixXf img = Eigen::MatrixXf::Zero(5, 7);
  ByteImage has = ByteImage::Zero(5, 7);
  img(2, 1) = 1.0f;
  img(2, 6) = 6.0f;
  has(2, 1) = has(2, 6) = 1;
  NearestFill fill(5, 7);
  fill.Apply(2, false, &img, &has);
  EXPECT_FLOAT_EQ(img(0, 1), 1.0f);  // 2 steps up
  EXPECT_FLOAT_EQ(img(2, 3), 1.0f);  // 2 right of the first
  EXPECT_FLOAT_EQ(img(2, 4), 6.0f);  // 2 left of the second
  EXPECT_EQ(has(0, 3), 0);           // 4 steps from both: stays empty
  EXPECT_FLOAT_EQ(img(2, 1), 1.0f);  // sources unchanged
  Eigen::MatrixXf wrapped = Eigen::MatrixXf::Zero(1, 7);
  ByteImage wh = ByteImage::Zero(1, 7);
  wrapped(0, 6) = 3.0f;
  wh(0, 6) = 1;
  fill.Resize(1, 7);
  fill.Apply(1, true, &wrapped, &wh);
  EXPECT_FLOAT_EQ(wrapped(0, 0), 3.0f);  // neighbour across the seam
  EXPECT_EQ(wh(0, 4), 0);
}

TEST(RangeImageProjector, ConfigErrorsNameThePath) {
  RangeImageConfig c;
  c.width = 2;
  try {
    RangeImageProjector p(c);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "sensors.range_image.width");
  }
  c = RangeImageConfig{};
  c.max_range = 0.1;
  try {
    RangeImageProjector p(c);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "sensors.range_image.max_range");
  }
}

}  // namespace
}  // namespace hmloco
