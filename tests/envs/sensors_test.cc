// Sensor ray casting: the terrain grid walk against MuJoCo's own mj_ray (heightfield and plane),
// robot-geom hits and exclusions, the depth camera against an analytic plane, the LiDAR's FOV,
// blind zone and pattern, and config errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "envs/scene.h"
#include "envs/sensors/depth_camera.h"
#include "envs/sensors/lidar.h"
#include "envs/sensors/ray_caster.h"
#include "envs/sensors/sensor_config.h"
#include "envs/sensors/terrain_grid.h"
#include "envs/terrain/terrain_map.h"
#include "tests/envs/env_test_config.h"
#include "tests/test_support.h"

namespace hmloco {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Sensor scene with a bumpy heightfield holding a 0.125 m step at x = 0.9.
// MuJoCo also reports hits on a heightfield's vertical sides, which TerrainGrid does not model (the
// terrain's flat border keeps sensors away from them); the agreement tests skip rays whose
// mj_ray hit lies on the grid's outline.
bool OnOutline(double x, double y, double half_x, double half_y) {
  return std::abs(x) > half_x - 1e-6 || std::abs(y) > half_y - 1e-6;
}
struct SensorScene {
  MjModelPtr m;
  MjDataPtr d;
  std::shared_ptr<const TerrainGrid> grid;
  SensorScene() {
    m.reset(testing::LoadTestModel("tests/data/sensor_scene.xml"));
    if (!m) return;
    const int g = mj_name2id(m.get(), mjOBJ_GEOM, "terrain");
    const int h = m->geom_dataid[g];
    const int nrow = m->hfield_nrow[h], ncol = m->hfield_ncol[h];
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> jitter(-0.05f, 0.05f);
    float* data = m->hfield_data + m->hfield_adr[h];
    for (int r = 0; r < nrow; ++r) {
      for (int c = 0; c < ncol; ++c) {
        const double x = -5.0 + 10.0 * c / (ncol - 1), y = -5.0 + 10.0 * r / (nrow - 1);
        data[r * ncol + c] = static_cast<float>(0.3 + 0.2 * std::sin(2.1 * x) * std::cos(1.7 * y) +
                                                (x > 0.9 ? 0.25 : 0.0)) +
                             jitter(rng);
      }
    }
    d.reset(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    grid = std::make_shared<TerrainGrid>(m.get(), g);
  }
};

// Writes an MJCF to a temporary file and loads it.
MjModelPtr LoadXmlString(const std::string& xml, const std::string& name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << xml;
  char error[1000] = "";
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  EXPECT_TRUE(m) << error;
  std::filesystem::remove(path);
  return m;
}

// A plane z = 0 and a static sensor head at height h whose camera looks forward (+x), pitched
// `pitch` rad down, and an upside-down LiDAR site at the same point.
MjModelPtr PlaneScene(double h, double pitch) {
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco><worldbody><geom name=\"terrain\" type=\"plane\" size=\"0 0 1\"/>"
    << "<body name=\"head\" pos=\"0 0 " << h << "\">"
    << "<camera name=\"depth_camera\" xyaxes=\"0 -1 0 " << std::sin(pitch) << " 0 "
    << std::cos(pitch) << "\"/>"
    << "<site name=\"depth_camera\" xyaxes=\"0 -1 0 " << std::sin(pitch) << " 0 " << std::cos(pitch)
    << "\"/>"
    << "<site name=\"lidar\" quat=\"0 1 0 0\"/></body></worldbody></mujoco>";
  return LoadXmlString(x.str(), "hmloco_sensor_plane_" + std::to_string(getpid()) + ".xml");
}

Eigen::Vector3d RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

TEST(TerrainGrid, AgreesWithMjRayOnHeightfield) {
  SensorScene s;
  ASSERT_TRUE(s.m);
  const int g = mj_name2id(s.m.get(), mjOBJ_GEOM, "terrain");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(-4.5, 4.5), uy(-4.5, 4.5), uz(0.35, 1.5);
  int hits = 0, shallow_hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const mjtNum o[3] = {ux(rng), uy(rng), uz(rng)};
    Eigen::Vector3d v = RandomUnit(rng);
    if (i % 2 == 0) v.z() = -std::abs(v.z()) * 0.3;  // many shallow rays
    v.normalize();
    const mjtNum dir[3] = {v.x(), v.y(), v.z()};
    const double ours = s.grid->Intersect(o, dir, 100.0);
    const double theirs = mj_rayHfield(s.m.get(), s.d.get(), g, o, dir);
    if (theirs >= 0 && OnOutline(o[0] + theirs * dir[0], o[1] + theirs * dir[1], 5.0, 5.0))
      continue;
    ASSERT_EQ(ours >= 0, theirs >= 0) << "ray " << i << " ours " << ours << " mj " << theirs;
    if (ours < 0) continue;
    ++hits;
    if (std::abs(v.z()) < 0.3) ++shallow_hits;
    EXPECT_NEAR(ours, theirs, 1e-6) << "ray " << i;
    // The hit lies on the grid's surface.
    EXPECT_NEAR(o[2] + ours * dir[2], s.grid->Height(o[0] + ours * dir[0], o[1] + ours * dir[1]),
                1e-6);
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(shallow_hits, 300);
}

TEST(TerrainGrid, SurelyHitsOnlyRaysThatHitAndMostDescendingOnes) {
  SensorScene s;
  ASSERT_TRUE(s.m);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ux(-4.0, 4.0), uy(-4.0, 4.0), uz(1.0, 1.6),
      ud(1.0, 12.0);
  double lowest = 1e9;
  for (int r = 0; r < s.grid->nrow(); ++r) {
    for (int c = 0; c < s.grid->ncol(); ++c) lowest = std::min<double>(lowest, s.grid->height(r, c));
  }
  int descending = 0, certified = 0;
  for (int i = 0; i < 4000; ++i) {
    const mjtNum o[3] = {ux(rng), uy(rng), uz(rng)};  // above the surface (below 0.3 m)
    Eigen::Vector3d v = RandomUnit(rng);
    if (i % 2 == 0) v.z() = -std::abs(v.z()) * 0.4;
    v.normalize();
    const mjtNum dir[3] = {v.x(), v.y(), v.z()};
    const double max_dist = ud(rng);
    const bool sure = s.grid->SurelyHits(o, dir, max_dist);
    if (sure) {
      ++certified;
      ASSERT_GE(s.grid->Intersect(o, dir, max_dist), 0.0) << "ray " << i;
    }
    if (v.z() >= 0.0) {
      EXPECT_FALSE(sure) << "an ascending ray from above the surface is never sure";
      continue;
    }
    // Certain by construction: it reaches the lowest height well inside the grid.
    const double t = (o[2] - lowest + 0.002) / -v.z();  // 2 mm below the lowest point
    const double x = o[0] + t * v.x(), y = o[1] + t * v.y();
    if (t + 0.01 < max_dist && std::abs(x) < 4.9 && std::abs(y) < 4.9) {
      ++descending;
      EXPECT_TRUE(sure) << "ray " << i;
    }
  }
  EXPECT_GT(descending, 500);
  EXPECT_GE(certified, descending);
  // Below the surface or outside the grid nothing is sure.
  const mjtNum down[3] = {0, 0, -1};
  const mjtNum below[3] = {0.0, 0.0, -1.0}, outside[3] = {7.0, 0.0, 2.0};
  EXPECT_FALSE(s.grid->SurelyHits(below, down, 10.0));
  EXPECT_FALSE(s.grid->SurelyHits(outside, down, 10.0));
}

TEST(TerrainGrid, HitsThePlateauAtTheHighestHeight) {
  // A plateau at the grid's maximum height: rays meeting it exactly at zmax must not be clipped.
  SensorScene s;
  ASSERT_TRUE(s.m);
  const int g = mj_name2id(s.m.get(), mjOBJ_GEOM, "terrain");
  const int h = s.m->geom_dataid[g];
  const int nrow = s.m->hfield_nrow[h], ncol = s.m->hfield_ncol[h];
  float* data = s.m->hfield_data + s.m->hfield_adr[h];
  for (int r = 0; r < nrow; ++r) {
    for (int c = 0; c < ncol; ++c) data[r * ncol + c] = c > ncol / 2 ? 1.0f : 0.3f;
  }
  const TerrainGrid grid(s.m.get(), g);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(0.5, 4.0), uy(-4, 4), uz(0.4, 2.0);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const mjtNum o[3] = {ux(rng), uy(rng), uz(rng)};
    Eigen::Vector3d v = RandomUnit(rng);
    v.z() = -std::abs(v.z());
    const mjtNum dir[3] = {v.x(), v.y(), v.z()};
    const double theirs = mj_rayHfield(s.m.get(), s.d.get(), g, o, dir);
    if (theirs < 0 || OnOutline(o[0] + theirs * dir[0], o[1] + theirs * dir[1], 5.0, 5.0)) continue;
    ++hits;
    ASSERT_NEAR(grid.Intersect(o, dir, 100.0), theirs, 1e-6) << i;
  }
  EXPECT_GT(hits, 1000);
}

TEST(TerrainGrid, MaxDistanceAndVerticalRays) {
  SensorScene s;
  ASSERT_TRUE(s.m);
  const mjtNum o[3] = {0.3, -0.4, 1.0};
  const mjtNum down[3] = {0, 0, -1};
  const double ground = s.grid->Height(0.3, -0.4);
  EXPECT_NEAR(s.grid->Intersect(o, down, 10.0), 1.0 - ground, 1e-9);
  EXPECT_EQ(s.grid->Intersect(o, down, 0.5 * (1.0 - ground)), -1.0);
  const mjtNum up[3] = {0, 0, 1};
  EXPECT_EQ(s.grid->Intersect(o, up, 10.0), -1.0);
  // Leaving the grid's extent: nothing beyond it.
  const mjtNum out[3] = {0, 1, 0};
  EXPECT_EQ(s.grid->Intersect(o, out, 100.0), -1.0);
}

TEST(TerrainGrid, FromTerrainMapMatchesTerrainHeightAndSceneModel) {
  TerrainConfig tc;
  tc.types = {"stairs_up", "rough", "boxes"};
  tc.num_levels = 2;
  tc.tile_size = 2.0;
  tc.platform = 0.5;
  tc.border = 0.5;
  tc.seed = 5;
  const TerrainMap map(tc);
  const TerrainGrid from_map(map);
  RobotConfig robot;  // the G1 model: the scene the env builds
  const MjModelPtr m = BuildSceneModel(robot, SimConfig{}, map);
  const int g = mj_name2id(m.get(), mjOBJ_GEOM, "terrain");
  const TerrainGrid from_model(m.get(), g);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> ux(-map.half_x(), map.half_x()),
      uy(-map.half_y(), map.half_y());
  for (int i = 0; i < 2000; ++i) {
    const double x = ux(rng), y = uy(rng);
    EXPECT_NEAR(from_map.Height(x, y), map.Height(x, y), 1e-6);
    // The model stores normalised float data: agreement to float precision of the elevation.
    EXPECT_NEAR(from_model.Height(x, y), map.Height(x, y), 1e-5);
  }
}

TEST(RayCaster, AgreesWithMjRayOnG1Heightfield) {
  const TerrainMap map(testing::MixedTerrainConfig(2, 3.0, 9));
  const MjModelPtr m = BuildSceneModel(RobotConfig{}, SimConfig{}, map);
  MjDataPtr d(mj_makeData(m.get()));
  const Eigen::Vector2d centre = map.TileCenter(1, 0);
  d->qpos[0] = centre.x() + 1.1;  // near the stairs, off the platform
  d->qpos[1] = centre.y();
  d->qpos[2] = map.Height(d->qpos[0], d->qpos[1]) + 0.79;
  mj_forward(m.get(), d.get());
  const int g = mj_name2id(m.get(), mjOBJ_GEOM, "terrain");
  auto grid = std::make_shared<TerrainGrid>(m.get(), g);
  SensorRayConfig rays;  // visual geoms (group 1)
  // A sensor origin in front of the pelvis, outside every geom: mj_ray excludes no body.
  const int pelvis = mj_name2id(m.get(), mjOBJ_BODY, "pelvis");
  RayCaster caster(m.get(), grid, rays, pelvis, Eigen::Vector3d(0.3, 0, 0.3), "sensors.depth");
  EXPECT_TRUE(caster.excluded_geoms().empty());
  EXPECT_GT(caster.robot_geoms().size(), 10u);
  const mjtNum* bpos = d->xpos + 3 * pelvis;
  const mjtNum origin[3] = {bpos[0] + 0.3, bpos[1], bpos[2] + 0.3};
  const mjtNum axis[3] = {0, 0, -1};
  caster.BeginFrame(d.get(), origin, axis, 0.0, M_PI);
  std::mt19937 rng(3);
  int robot_hits = 0, hits = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d v = RandomUnit(rng);
    const mjtNum dir[3] = {v.x(), v.y(), v.z()};
    const double ours = caster.Cast(dir, 50.0);
    const double theirs = caster.CastMjRay(dir, 50.0);
    if (theirs >= 0 && OnOutline(origin[0] + theirs * dir[0], origin[1] + theirs * dir[1],
                                 map.half_x(), map.half_y())) {
      continue;
    }
    ASSERT_EQ(ours >= 0, theirs >= 0) << i;
    if (ours < 0) continue;
    ++hits;
    EXPECT_NEAR(ours, theirs, 1e-3) << i;
    const double ground = grid->Intersect(origin, dir, 50.0);
    if (ground < 0 || ours < ground - 1e-6) ++robot_hits;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(robot_hits, 50);  // the robot's own body is in view and hit
}

TEST(RayCaster, RobotGeomsGroupsVisibilityAndHousing) {
  SensorScene s;
  ASSERT_TRUE(s.m);
  const int head = mj_name2id(s.m.get(), mjOBJ_BODY, "head");
  const int lidar_site = mj_name2id(s.m.get(), mjOBJ_SITE, "lidar");
  const Eigen::Vector3d in_head(s.m->site_pos[3 * lidar_site], s.m->site_pos[3 * lidar_site + 1],
                                s.m->site_pos[3 * lidar_site + 2]);
  RayCaster caster(s.m.get(), s.grid, SensorRayConfig{}, head, in_head, "sensors.lidar");
  const auto name = [&](int g) { return std::string(mj_id2name(s.m.get(), mjOBJ_GEOM, g)); };
  ASSERT_EQ(caster.excluded_geoms().size(), 1u);
  EXPECT_EQ(name(caster.excluded_geoms()[0]), "head");
  std::vector<std::string> names;
  for (int g : caster.robot_geoms()) names.push_back(name(g));
  EXPECT_EQ(names, (std::vector<std::string>{"torso", "arm", "hand"}));

  const mjtNum* o = s.d->site_xpos + 3 * lidar_site;
  const mjtNum axis[3] = {0, 0, 1};
  caster.BeginFrame(s.d.get(), o, axis, 0.0, M_PI);
  // Straight down from the head: the torso box top (robot z 0.6 + 0.25) is hit, not the head.
  const mjtNum down[3] = {0, 0, -1};
  EXPECT_NEAR(caster.Cast(down, 10.0), o[2] - (0.6 + 0.25), 1e-9);
  // Towards the hand sphere centre: distance to its surface.
  const int hand = mj_name2id(s.m.get(), mjOBJ_GEOM, "hand");
  Eigen::Vector3d to_hand(s.d->geom_xpos[3 * hand] - o[0], s.d->geom_xpos[3 * hand + 1] - o[1],
                          s.d->geom_xpos[3 * hand + 2] - o[2]);
  const double dist = to_hand.norm();
  to_hand.normalize();
  const mjtNum dh[3] = {to_hand.x(), to_hand.y(), to_hand.z()};
  EXPECT_NEAR(caster.Cast(dh, 10.0), dist - 0.06, 1e-9);
  // Through the invisible box and the group-3 sphere: the terrain behind them is hit.
  for (const char* ignored : {"ghost", "collision_only"}) {
    const int gi = mj_name2id(s.m.get(), mjOBJ_GEOM, ignored);
    const mjtNum tx[3] = {s.d->geom_xpos[3 * gi], s.d->geom_xpos[3 * gi + 1],
                          s.d->geom_xpos[3 * gi + 2]};
    const mjtNum from[3] = {tx[0], tx[1], tx[2] + 0.5};
    caster.BeginFrame(s.d.get(), from, axis, 0.0, M_PI);
    EXPECT_NEAR(caster.Cast(down, 10.0), from[2] - s.grid->Height(tx[0], tx[1]), 1e-9) << ignored;
  }
}

TEST(DepthCamera, PlaneGivesAnalyticDepthPerPixel) {
  const double h = 0.9, pitch = 40 * kDeg;
  const MjModelPtr m = PlaneScene(h, pitch);
  MjDataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  auto grid = std::make_shared<TerrainGrid>(m.get(), mj_name2id(m.get(), mjOBJ_GEOM, "terrain"));
  for (const char* kind : {"site", "camera"}) {
    DepthCameraConfig config;
    config.mount.kind = kind;
    DepthCamera camera(m.get(), grid, config);
    Eigen::MatrixXf depth;
    camera.Render(d.get(), &depth);
    ASSERT_EQ(depth.rows(), 120);
    ASSERT_EQ(depth.cols(), 160);
    const double fy = 60.0 / std::tan(31 * kDeg);
    int near_max = 0;
    for (int row = 0; row < 120; ++row) {
      // Unnormalised pixel ray = X right + Y up + optical axis; it meets z = 0 after
      // s = h / (sin(pitch) - Y cos(pitch)), which is also the depth along the optical axis.
      const double y_img = -(row + 0.5 - 60.0) / fy;
      const double denom = std::sin(pitch) - y_img * std::cos(pitch);
      double expected = denom > 0 ? h / denom : 1e9;
      if (expected > 3.0) expected = 3.0;
      if (expected == 3.0) ++near_max;
      for (int col = 0; col < 160; ++col) {
        ASSERT_NEAR(depth(row, col), expected, 2e-6) << kind << " " << row << " " << col;
      }
    }
    EXPECT_GT(near_max, 0);  // the top rows see beyond max_range
    Eigen::MatrixXf baseline;
    camera.RenderMjRay(d.get(), &baseline);
    EXPECT_LT((depth - baseline).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TEST(DepthCamera, SeesTheRobotAndMatchesMjRayOnHeightfield) {
  SensorScene s;
  ASSERT_TRUE(s.m);
  DepthCameraConfig config;
  DepthCamera camera(s.m.get(), s.grid, config);
  // The camera sits 1 cm in front of the head sphere, within the housing clearance.
  ASSERT_EQ(camera.caster().excluded_geoms().size(), 1u);
  EXPECT_STREQ(mj_id2name(s.m.get(), mjOBJ_GEOM, camera.caster().excluded_geoms()[0]), "head");
  Eigen::MatrixXf depth, baseline;
  camera.Render(s.d.get(), &depth);
  camera.RenderMjRay(s.d.get(), &baseline);
  // mj_ray excludes the head body, the same geoms, so both agree pixel for pixel.
  EXPECT_LT((depth - baseline).cwiseAbs().maxCoeff(), 1e-4);
  // The pixel looking at the hand's centre reads the depth of its near surface.
  const int hand = mj_name2id(s.m.get(), mjOBJ_GEOM, "hand");
  const int site = mj_name2id(s.m.get(), mjOBJ_SITE, "depth_camera");
  const mjtNum* o = s.d->site_xpos + 3 * site;
  const mjtNum* r = s.d->site_xmat + 9 * site;
  Eigen::Vector3d w(s.d->geom_xpos[3 * hand] - o[0], s.d->geom_xpos[3 * hand + 1] - o[1],
                    s.d->geom_xpos[3 * hand + 2] - o[2]);
  // Into the camera frame: c = R^T w.
  const Eigen::Vector3d c(r[0] * w[0] + r[3] * w[1] + r[6] * w[2],
                          r[1] * w[0] + r[4] * w[1] + r[7] * w[2],
                          r[2] * w[0] + r[5] * w[1] + r[8] * w[2]);
  const double fx = 80.0 / std::tan(37.5 * kDeg), fy = 60.0 / std::tan(31 * kDeg);
  const double col = 80.0 + fx * (c.x() / -c.z()), row = 60.0 - fy * (c.y() / -c.z());
  const int ic = static_cast<int>(col), ir = static_cast<int>(row);
  ASSERT_TRUE(ic >= 0 && ic < 160 && ir >= 0 && ir < 120);
  const Eigen::Vector3d ray = camera.PixelDirection(ir, ic);
  // Sphere hit along the pixel ray (camera frame), then depth = -z of the hit point.
  const double b = ray.dot(c), disc = b * b - (c.squaredNorm() - 0.06 * 0.06);
  ASSERT_GT(disc, 0.0);
  const double t = b - std::sqrt(disc);
  EXPECT_NEAR(depth(ir, ic), -t * ray.z(), 1e-5);
}

// The rasterized terrain against one grid-marched ray per pixel, on stairs, boxes and rough
// ground, from cameras placed and turned at random (pitched, rolled, some near the steps): the
// same depth at every pixel centre but the few whose ray grazes a silhouette edge.
TEST(DepthCamera, RasterizedTerrainEqualsTheRayMarchPerPixel) {
  const TerrainMap map(testing::MixedTerrainConfig(3, 4.0, 4));
  const MjModelPtr m = BuildSceneModel(RobotConfig{}, SimConfig{}, map);
  MjDataPtr d(mj_makeData(m.get()));
  auto grid = std::make_shared<TerrainGrid>(m.get(), mj_name2id(m.get(), mjOBJ_GEOM, "terrain"));
  DepthCamera camera(m.get(), grid, DepthCameraConfig{});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXf raster, march;
  int64_t pixels = 0, off = 0, near_range = 0, robot_pixels = 0;
  for (int pose = 0; pose < 24; ++pose) {
    mj_resetData(m.get(), d.get());
    const Eigen::Vector2d c = map.TileCenter(pose % 3, (pose / 3) % 4);
    d->qpos[0] = c.x() + 1.5 * u(rng);
    d->qpos[1] = c.y() + 1.5 * u(rng);
    d->qpos[2] = map.Height(d->qpos[0], d->qpos[1]) + 0.5 + 0.3 * (u(rng) + 1.0);
    // A random heading, up to +-0.6 rad of pitch and +-0.4 of roll on the free joint.
    const double yaw = M_PI * u(rng), pitch = 0.6 * u(rng), roll = 0.4 * u(rng);
    mjtNum q[4], qy[4], qp[4], qr[4], tmp[4];
    const mjtNum z[3] = {0, 0, 1}, y[3] = {0, 1, 0}, x[3] = {1, 0, 0};
    mju_axisAngle2Quat(qy, z, yaw);
    mju_axisAngle2Quat(qp, y, pitch);
    mju_axisAngle2Quat(qr, x, roll);
    mju_mulQuat(tmp, qy, qp);
    mju_mulQuat(q, tmp, qr);
    mju_copy4(d->qpos + 3, q);
    mj_forward(m.get(), d.get());
    camera.Render(d.get(), &raster);
    camera.RenderRayMarch(d.get(), &march);
    for (Eigen::Index k = 0; k < raster.size(); ++k) {
      const double a = raster.data()[k], b = march.data()[k];
      ++pixels;
      if (b > 0.0 && b < 2.999) ++near_range;
      if (std::abs(a - b) > 1e-4) ++off;
    }
    // Robot pixels: nearer than the terrain alone would be (the ray march sees the robot too).
    robot_pixels += ((march.array() + 1e-3f) < raster.array()).count();
  }
  EXPECT_GT(near_range, pixels / 4);  // most frames see terrain within range
  EXPECT_EQ(robot_pixels, 0);  // both methods see the same robot pixels (counted in `off`)
  EXPECT_LT(off, pixels / 2000) << off << " of " << pixels << " pixels differ";
}

TEST(Lidar, PlanePointsInFovBeyondBlindZoneAtAnalyticHeight) {
  const double h = 1.2;
  const MjModelPtr m = PlaneScene(h, 0.5);
  MjDataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  auto grid = std::make_shared<TerrainGrid>(m.get(), mj_name2id(m.get(), mjOBJ_GEOM, "terrain"));
  LidarConfig config;
  Lidar lidar(m.get(), grid, config);
  EXPECT_TRUE(lidar.projection_from_sensor().isApprox(
      Eigen::Matrix3d(Eigen::Vector3d(1, -1, -1).asDiagonal())));
  Eigen::Matrix3Xf points;
  const int count = lidar.Scan(d.get(), 0, &points);
  Eigen::Matrix3Xd dirs;
  lidar.PatternDirections(0, &dirs);
  // Upside down: sensor +z is world down, so a ray of sensor elevation e > 0 meets the floor at
  // range h / sin(e) (kept if within 40 m); e <= 0 looks up and misses.
  int expected = 0;
  for (int k = 0; k < dirs.cols(); ++k) {
    const double s = dirs(2, k);
    if (s > 0 && h / s <= config.max_range) ++expected;
  }
  EXPECT_EQ(count, expected);
  EXPECT_GT(count, 15000);
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d p = points.col(k).cast<double>();
    const double r = p.norm();
    const double el = std::asin(p.z() / r) / kDeg;
    EXPECT_GE(el, -7.0 - 1e-4);
    EXPECT_LE(el, 52.0 + 1e-4);
    EXPECT_GE(r, config.blind_zone);
    EXPECT_LE(r, config.max_range + 1e-4);
    EXPECT_NEAR(p.z(), h, 1e-5);
  }
  Eigen::Matrix3Xf baseline;
  EXPECT_EQ(lidar.ScanMjRay(d.get(), 0, &baseline), count);
  EXPECT_LT((points.leftCols(count) - baseline.leftCols(count)).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Lidar, G1HeadMountSeesTheFloorPastItsHousing) {
  const MjModelPtr m(testing::LoadTestModel("tests/data/g1_plane.xml"));
  ASSERT_TRUE(m);
  MjDataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  auto grid = std::make_shared<TerrainGrid>(m.get(), mj_name2id(m.get(), mjOBJ_GEOM, "terrain"));
  Lidar lidar(m.get(), grid, LidarConfig{});
  // The site sits inside the head sphere and 6 mm above the neck capsule: both are housing.
  std::vector<std::string> housing;
  for (int g : lidar.caster().excluded_geoms()) {
    housing.push_back(mj_id2name(m.get(), mjOBJ_GEOM, g) ? mj_id2name(m.get(), mjOBJ_GEOM, g) : "");
  }
  EXPECT_EQ(housing.size(), 2u);
  EXPECT_NE(std::find(housing.begin(), housing.end(), "head"), housing.end());
  EXPECT_TRUE(lidar.projection_from_sensor().isApprox(
      Eigen::Matrix3d(Eigen::Vector3d(1, -1, -1).asDiagonal())));
  Eigen::Matrix3Xf points;
  const int count = lidar.Scan(d.get(), 0, &points);
  mjtNum pos[3], mat[9];
  lidar.mount().Pose(d.get(), pos, mat);
  // Each return lies on the floor (world z = 0) or on the robot, nearer than the floor along its
  // ray (the torso and shoulders below the head block some steep rays).
  int floor = 0, body = 0;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d p = points.col(k).cast<double>();
    const double dz = mat[6] * p.x() + mat[7] * p.y() + mat[8] * p.z();
    const double z = pos[2] + dz;
    if (std::abs(z) < 1e-4) {
      ++floor;
    } else {
      ASSERT_LT(dz, 0.0) << k;
      ASSERT_LT(p.norm(), pos[2] * p.norm() / -dz) << k;  // floor distance along the ray
      ASSERT_LT(p.norm(), 0.5) << k;
      ++body;
    }
  }
  EXPECT_GT(floor, 0.55 * lidar.points_per_frame());
  EXPECT_GT(body, 0);
}

TEST(Lidar, BlindZoneDropsTheRobotsOwnNearGeoms) {
  SensorScene s;
  ASSERT_TRUE(s.m);
  LidarConfig config;
  config.blind_zone = 0.3;  // the torso top lies 0.12 m below the sensor
  Lidar lidar(s.m.get(), s.grid, config);
  Eigen::Matrix3Xf points;
  const int count = lidar.Scan(s.d.get(), 3, &points);
  ASSERT_GT(count, 1000);
  for (int k = 0; k < count; ++k) EXPECT_GE(points.col(k).norm(), 0.3f - 1e-5f);
}

TEST(Lidar, PatternDeterministicNonRepeatingAndSpread) {
  SensorScene s;
  ASSERT_TRUE(s.m);
  LidarConfig config;
  Lidar a(s.m.get(), s.grid, config), b(s.m.get(), s.grid, config);
  config.seed = 1;
  Lidar c(s.m.get(), s.grid, config);
  Eigen::Matrix3Xd f0, f0_again, f1, seeded;
  a.PatternDirections(0, &f0);
  b.PatternDirections(0, &f0_again);
  a.PatternDirections(1, &f1);
  c.PatternDirections(0, &seeded);
  EXPECT_EQ(f0, f0_again);
  EXPECT_GT((f0 - f1).colwise().norm().minCoeff(), 1e-6);
  EXPECT_GT((f0 - seeded).colwise().norm().minCoeff(), 1e-6);
  // A far frame differs too, and directions are unit and within the FOV.
  Eigen::Matrix3Xd far;
  a.PatternDirections(123456, &far);
  EXPECT_GT((f0 - far).colwise().norm().minCoeff(), 1e-6);
  for (const Eigen::Matrix3Xd* dirs : {&f0, &far}) {
    EXPECT_LT((dirs->colwise().norm().array() - 1.0).abs().maxCoeff(), 1e-12);
    for (int k = 0; k < dirs->cols(); ++k) {
      const double el = std::asin((*dirs)(2, k)) / kDeg;
      ASSERT_GE(el, -7.0 - 1e-9);
      ASSERT_LE(el, 52.0 + 1e-9);
    }
  }
  // Low discrepancy: one frame covers nearly every cell of a 276 x 40 azimuth/elevation grid
  // (20000 points on 11040 cells; independent uniform draws would leave ~16 % empty, R2 ~3 %).
  std::vector<int> hits(276 * 40, 0);
  for (int k = 0; k < f0.cols(); ++k) {
    const double az = std::atan2(f0(1, k), f0(0, k)) + M_PI;
    const double el = std::asin(f0(2, k)) / kDeg;
    const int col = std::min(275, static_cast<int>(az / (2 * M_PI) * 276));
    const int row = std::min(39, static_cast<int>((el + 7.0) / 59.0 * 40));
    ++hits[row * 276 + col];
  }
  int empty = 0;
  for (int n : hits) empty += n == 0;
  EXPECT_LT(empty, 0.05 * hits.size());
}

TEST(SensorConfig, ErrorsNameTheConfigPath) {
  SensorScene s;
  ASSERT_TRUE(s.m);
  const auto path_of = [](const auto& f) {
    try {
      f();
    } catch (const ConfigError& e) {
      return e.path();
    }
    return std::string("no error");
  };
  DepthCameraConfig depth;
  depth.width = 0;
  EXPECT_EQ(path_of([&] { DepthCamera(s.m.get(), s.grid, depth); }), "sensors.depth.width");
  depth = DepthCameraConfig{};
  depth.max_range = 0.05;
  EXPECT_EQ(path_of([&] { DepthCamera(s.m.get(), s.grid, depth); }), "sensors.depth.max_range");
  depth = DepthCameraConfig{};
  depth.mount.name = "no_such_site";
  EXPECT_EQ(path_of([&] { DepthCamera(s.m.get(), s.grid, depth); }), "sensors.depth.mount.name");
  LidarConfig lidar;
  lidar.rays.terrain_geom = "floor";
  EXPECT_EQ(path_of([&] { Lidar(s.m.get(), s.grid, lidar); }), "sensors.lidar.rays.terrain_geom");
  lidar = LidarConfig{};
  lidar.rays.robot_geom_groups = {7};
  EXPECT_EQ(path_of([&] { Lidar(s.m.get(), s.grid, lidar); }),
            "sensors.lidar.rays.robot_geom_groups");
  lidar = LidarConfig{};
  lidar.elevation_min_deg = 60;
  EXPECT_EQ(path_of([&] { Lidar(s.m.get(), s.grid, lidar); }), "sensors.lidar.elevation_max_deg");
  lidar = LidarConfig{};
  lidar.mount.kind = "body";
  EXPECT_EQ(path_of([&] { Lidar(s.m.get(), s.grid, lidar); }), "sensors.lidar.mount.kind");
}

}  // namespace
}  // namespace hmloco
