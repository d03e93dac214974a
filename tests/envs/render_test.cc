// Headless rendering (OSMesa): a frame of the scene, depth of a plane against the pinhole model,
// the top-down row order, overlay geoms in the scene and in the image, heightmap points
// inverting the ground-truth sampler, and the follow camera's filter.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include "envs/heightmap/ground_truth_heightmap_source.h"
#include "envs/heightmap/heightmap_grid.h"
#include "envs/render/follow_camera.h"
#include "envs/render/offscreen_renderer.h"
#include "envs/render/overlay_geoms.h"
#include "envs/render/robot_overlay.h"
#include "envs/render/rollout_renderer.h"
#include "envs/scene.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {
namespace {

TerrainMap PlaneTerrain() {
  TerrainConfig c;
  c.mode = "plane";
  return TerrainMap(c);
}

MjModelPtr PlaneScene(const std::string& robot_mjcf) {
  RobotConfig robot;
  robot.mjcf = robot_mjcf;
  return BuildSceneModel(robot, SimConfig(), PlaneTerrain());
}

// A free camera looking at `lookat`; returns the analytic pose MuJoCo derives from it.
struct CameraPose {
  Eigen::Vector3d pos, forward, up, right;
};
CameraPose SetFreeCamera(mjvCamera* cam, const Eigen::Vector3d& lookat, double distance,
                         double azimuth_deg, double elevation_deg) {
  mjv_defaultCamera(cam);
  cam->type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam->lookat[i] = lookat[i];
  cam->distance = distance;
  cam->azimuth = azimuth_deg;
  cam->elevation = elevation_deg;
  const double a = azimuth_deg * M_PI / 180, e = elevation_deg * M_PI / 180;
  CameraPose p;
  p.forward = {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
  p.up = {-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e)};
  p.right = p.forward.cross(p.up);
  p.pos = lookat - distance * p.forward;
  return p;
}

// Ray of pixel (row from the top, col) for the free camera's vertical field of view and the
// image aspect; forward component 1, so a hit at parameter t has optical-axis depth t.
Eigen::Vector3d PixelRay(const CameraPose& p, double fovy_deg, int w, int h, int row, int col) {
  const double ty = std::tan(0.5 * fovy_deg * M_PI / 180), tx = ty * w / h;
  const double x = (2.0 * (col + 0.5) / w - 1.0) * tx;
  const double y = (1.0 - 2.0 * (row + 0.5) / h) * ty;
  return p.forward + x * p.right + y * p.up;
}

TEST(OffscreenRenderer, RendersTheSceneWithManyColors) {
  const MjModelPtr model = PlaneScene("assets/g1/g1.xml");
  MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  RenderConfig rc;
  rc.width = 160;
  rc.height = 120;
  OffscreenRenderer renderer(model.get(), rc);
  mjvCamera cam;
  SetFreeCamera(&cam, Eigen::Vector3d(0, 0, 0.6), 2.5, 135, -15);
  renderer.UpdateScene(data.get(), &cam);
  EXPECT_GE(renderer.scene()->ngeom, 20);  // terrain + the G1's visual geoms
  renderer.Render();
  std::vector<unsigned char> rgb(160 * 120 * 3);
  renderer.ReadPixels(rgb.data(), nullptr);
  std::set<int> colors;
  for (size_t i = 0; i < rgb.size(); i += 3)
    colors.insert(rgb[i] << 16 | rgb[i + 1] << 8 | rgb[i + 2]);
  EXPECT_GT(colors.size(), 50u);

  // The robot is in the middle of the view: hiding its geom group changes the centre pixels.
  renderer.option()->geomgroup[1] = 0;
  renderer.UpdateScene(data.get(), &cam);
  renderer.Render();
  std::vector<unsigned char> no_robot(rgb.size());
  renderer.ReadPixels(no_robot.data(), nullptr);
  int changed = 0;
  for (int r = 40; r < 80; ++r) {
    for (int c = 60; c < 100; ++c) {
      const size_t i = (r * 160 + c) * 3;
      changed += std::abs(rgb[i] - no_robot[i]) + std::abs(rgb[i + 1] - no_robot[i + 1]) > 30;
    }
  }
  EXPECT_GT(changed, 100);
}

TEST(OffscreenRenderer, DepthOfAPlaneMatchesThePinholeModel) {
  const MjModelPtr model = PlaneScene("tests/data/tiny_robot.xml");  // robot geoms: group 3
  MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  RenderConfig rc;
  rc.width = 160;
  rc.height = 120;
  rc.geom_groups = 0b1;  // terrain only (no robot, no imu site)
  rc.site_groups = 0;
  rc.shadows = rc.reflections = rc.skybox = false;
  OffscreenRenderer renderer(model.get(), rc);
  std::vector<float> depth(160 * 120);
  const double fovy = model->vis.global.fovy;

  // Straight down from 1.7 m: every pixel sees the plane at 1.7 m along the optical axis.
  mjvCamera cam;
  SetFreeCamera(&cam, Eigen::Vector3d(3, -1, 0), 1.7, 30, -90);
  renderer.UpdateScene(data.get(), &cam);
  renderer.Render();
  renderer.ReadPixels(nullptr, depth.data());
  for (float z : depth) ASSERT_NEAR(z, 1.7, 0.017);
  EXPECT_NEAR(renderer.near_plane(), model->vis.map.znear * model->stat.extent, 1e-6);

  // Tilted 40 deg down: depth t where pos + t * ray(pixel) meets z = 0. Rows far from the
  // centre differ by ~2x, so this also fixes the top-down row order.
  const CameraPose pose = SetFreeCamera(&cam, Eigen::Vector3d(0, 0, 0), 2.0, -60, -40);
  renderer.UpdateScene(data.get(), &cam);
  renderer.Render();
  renderer.ReadPixels(nullptr, depth.data());
  double worst = 0;
  for (int r = 0; r < 120; ++r) {
    for (int c = 0; c < 160; ++c) {
      const Eigen::Vector3d ray = PixelRay(pose, fovy, 160, 120, r, c);
      const double t = -pose.pos.z() / ray.z();
      worst = std::max(worst, std::abs(depth[r * 160 + c] - t) / t);
    }
  }
  EXPECT_LT(worst, 0.015);
  EXPECT_GT(depth[0], 1.3 * depth[119 * 160]);  // top row sees farther ground
}

TEST(OffscreenRenderer, RgbRowsComeTopDownAndColumnsLeftToRight) {
  const MjModelPtr model = PlaneScene("tests/data/tiny_robot.xml");
  MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  RenderConfig rc;
  rc.width = 160;
  rc.height = 120;
  rc.geom_groups = 0b1;
  OffscreenRenderer renderer(model.get(), rc);
  mjvCamera cam;
  const CameraPose pose = SetFreeCamera(&cam, Eigen::Vector3d(0, 0, 0), 2.0, 0, -90);
  // A red sphere up and to the right of the optical axis, 1 m in front of the camera.
  const Eigen::Vector3d centre = pose.pos + 1.0 * pose.forward + 0.2 * pose.up + 0.3 * pose.right;
  renderer.UpdateScene(data.get(), &cam);
  ASSERT_EQ(AddSpheres(renderer.scene(), centre, 0.05, Rgba{1, 0, 0, 1}), 1);
  renderer.Render();
  std::vector<unsigned char> rgb(160 * 120 * 3);
  renderer.ReadPixels(rgb.data(), nullptr);
  double sum_r = 0, sum_c = 0;
  int n = 0;
  for (int r = 0; r < 120; ++r) {
    for (int c = 0; c < 160; ++c) {
      const unsigned char* p = &rgb[(r * 160 + c) * 3];
      if (p[0] > 120 && p[1] < 60 && p[2] < 60) sum_r += r, sum_c += c, ++n;
    }
  }
  ASSERT_GT(n, 20);
  // Pinhole projection of the centre: x = 0.3 / tan(fovx/2), y = 0.2 / tan(fovy/2) in NDC.
  const double ty = std::tan(0.5 * model->vis.global.fovy * M_PI / 180), tx = ty * 160 / 120;
  EXPECT_NEAR(sum_c / n, (0.3 / tx + 1) * 0.5 * 160, 2.0);
  EXPECT_NEAR(sum_r / n, (1 - 0.2 / ty) * 0.5 * 120, 2.0);
}

TEST(OffscreenRenderer, RejectsSizesBeyondTheOffscreenBuffer) {
  const MjModelPtr model = PlaneScene("tests/data/tiny_robot.xml");
  RenderConfig rc;
  rc.width = model->vis.global.offwidth + 2;
  try {
    OffscreenRenderer renderer(model.get(), rc);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("offwidth"), std::string::npos) << e.what();
  }
}

TEST(OverlayGeoms, AreCountedInTheSceneAndStopWhenItIsFull) {
  const MjModelPtr model = PlaneScene("tests/data/tiny_robot.xml");
  MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  RenderConfig rc;
  rc.width = 64;
  rc.height = 48;
  rc.max_geoms = model->ngeom + 170;
  OffscreenRenderer renderer(model.get(), rc);
  mjvCamera cam;
  SetFreeCamera(&cam, Eigen::Vector3d(0, 0, 0.5), 2, 90, -20);
  renderer.UpdateScene(data.get(), &cam);
  mjvScene* scene = renderer.scene();
  const int base = scene->ngeom;

  RobotState state;
  state.base_pos_w = {1, 2, 0.78};
  state.base_yaw = M_PI / 2;
  state.base_quat_w = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  state.command.vx = 0.5;
  state.base_lin_vel_b = {0.4, 0.1, 0.05};
  RobotOverlayConfig oc;
  EXPECT_EQ(AddVelocityArrows(scene, state, oc), 2);
  ASSERT_EQ(scene->ngeom, base + 2);
  // The command arrow: +x in the base frame is +y in the world at yaw 90 deg; length 0.5.
  const mjvGeom& arrow = scene->geoms[base];
  EXPECT_EQ(arrow.type, mjGEOM_ARROW);
  EXPECT_EQ(arrow.category, mjCAT_DECOR);
  EXPECT_NEAR(arrow.size[2], 0.5, 1e-6);
  EXPECT_NEAR(arrow.pos[2], 0.78 + oc.arrow_height, 1e-6);
  EXPECT_NEAR(arrow.mat[5], 1.0, 1e-6);  // the arrow's z axis (third column) is world +y
  EXPECT_NEAR(scene->geoms[base + 1].size[2], std::hypot(0.4, 0.1), 1e-6);

  state.command.vx = 0;  // standing: the command arrow is not drawn
  EXPECT_EQ(AddVelocityArrows(scene, state, oc), 1);

  const HeightmapGrid grid = HeightmapGrid::FromConfig(HeightmapConfig());  // 165 points
  Eigen::Matrix3Xd points(3, grid.num_points());
  points.setZero();
  EXPECT_EQ(AddSpheres(scene, points, 0.01, oc.heightmap_rgba[0]), 165);
  EXPECT_EQ(scene->ngeom, base + 168);
  // Two places left.
  EXPECT_EQ(AddSpheres(scene, points, 0.01, oc.heightmap_rgba[1]), scene->maxgeom - base - 168);
  EXPECT_EQ(scene->ngeom, scene->maxgeom);
  EXPECT_FALSE(
      AddArrow(scene, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.01, oc.command_rgba));
  EXPECT_EQ(scene->ngeom, scene->maxgeom);
}

TEST(RobotOverlay, HeightmapPointsInvertTheGroundTruthSampler) {
  TerrainConfig tc;
  tc.types = {"rough", "stairs_up"};
  tc.num_levels = 2;
  tc.tile_size = 4;
  tc.seed = 5;
  const TerrainMap terrain(tc);
  HeightmapConfig hc;
  const HeightmapGrid grid = HeightmapGrid::FromConfig(hc);
  const Eigen::Vector3d base(1.3, 2.1, terrain.Height(1.3, 2.1) + 0.8);
  const double yaw = 2.4;
  std::vector<double> values(grid.num_points());
  SampleGroundTruthHeightmap(terrain, grid, hc, base, yaw, values.data());
  Eigen::Matrix3Xd points;
  HeightmapPointsWorld(grid, hc.base_offset, base, yaw, values.data(), &points);
  ASSERT_EQ(points.cols(), grid.num_points());
  const Eigen::Rotation2Dd rot(yaw);
  for (int i = 0; i < grid.num_points(); ++i) {
    const Eigen::Vector2d xy = base.head<2>() + rot * grid.points.col(i);
    EXPECT_NEAR(points(0, i), xy.x(), 1e-12);
    EXPECT_NEAR(points(1, i), xy.y(), 1e-12);
    EXPECT_NEAR(points(2, i), terrain.Height(xy.x(), xy.y()), 1e-9);  // on the terrain
  }
}

TEST(FollowCamera, LowPassesPositionAndTurnsTheShortWayRound) {
  FollowCameraConfig fc;
  fc.time_constant_s = 0.5;
  fc.azimuth_deg = 30;
  FollowCamera camera(fc);
  camera.Reset(Eigen::Vector3d(1, 2, 0.8), 3.1);
  EXPECT_NEAR(camera.camera()->lookat[2], 0.8 + fc.lookat_height, 1e-12);
  EXPECT_NEAR(camera.camera()->azimuth, 30 + 3.1 * 180 / M_PI, 1e-9);
  camera.Update(Eigen::Vector3d(2, 2, 0.8), -3.1, 0.1);
  const double alpha = 1 - std::exp(-0.1 / 0.5);
  EXPECT_NEAR(camera.lookat().x(), 1 + alpha, 1e-12);
  // -3.1 is 0.083 rad past +pi from 3.1: the azimuth grows by alpha of that, not by -6.2 rad.
  const double step = 2 * M_PI - 6.2;
  EXPECT_NEAR(camera.camera()->azimuth, 30 + (3.1 + alpha * step) * 180 / M_PI, 1e-9);
  fc.time_constant_s = 0;
  FollowCamera rigid(fc);
  rigid.Update(Eigen::Vector3d(5, 0, 1), 0.0, 0.02);
  EXPECT_NEAR(rigid.camera()->lookat[0], 5, 1e-12);
}

// Mean column of the pure red pixels (-1 when there are none).
double RedColumn(const std::vector<unsigned char>& rgb, int w) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) {
    if (rgb[i] > 120 && rgb[i + 1] < 60 && rgb[i + 2] < 60) sum += (i / 3) % w, ++n;
  }
  return n > 0 ? sum / n : -1;
}

TEST(FollowCamera, AzimuthZeroViewsTheRobotFromBehind) {
  const MjModelPtr model = PlaneScene("tests/data/tiny_robot.xml");
  MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  RenderConfig rc;
  rc.width = 160;
  rc.height = 120;
  OffscreenRenderer renderer(model.get(), rc);
  FollowCameraConfig fc;
  fc.azimuth_deg = 0;
  FollowCamera camera(fc);
  std::vector<unsigned char> rgb(160 * 120 * 3);
  // A sphere on the robot's left must show left of the image centre, for any heading.
  for (double yaw : {0.0, M_PI / 2, -2.5}) {
    const Eigen::Vector3d base(1, -2, 0.8);
    camera.Reset(base, yaw);
    const Eigen::Vector3d left = base + 0.5 * Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0);
    renderer.UpdateScene(data.get(), camera.camera());
    AddSpheres(renderer.scene(), left, 0.08, Rgba{1, 0, 0, 1});
    renderer.Render();
    renderer.ReadPixels(rgb.data(), nullptr);
    const double col = RedColumn(rgb, 160);
    EXPECT_GE(col, 0) << "yaw " << yaw;
    EXPECT_LT(col, 60) << "yaw " << yaw;
  }
}

TEST(RolloutRenderer, DrawsTheArrowsAndBothHeightmapColors) {
  const MjModelPtr model = PlaneScene("tests/data/tiny_robot.xml");
  MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  RolloutRenderConfig config;
  config.render.width = 160;
  config.render.height = 120;
  config.render.shadows = false;
  config.camera.distance = 3.0;
  config.overlay.point_radius = 0.03;
  const HeightmapGrid grid = HeightmapGrid::FromConfig(HeightmapConfig());
  RolloutRenderer renderer(model.get(), grid, 0.78, config);
  RobotState state;
  state.base_pos_w = {0, 0, 0.78};
  state.command.vx = 1.0;
  state.base_lin_vel_b = {0, 0.8, 0};
  renderer.ResetCamera(state);

  auto count = [&](const std::vector<unsigned char>& rgb, const Rgba& color) {
    int n = 0;
    for (size_t i = 0; i < rgb.size(); i += 3) {
      bool match = true;
      for (int k = 0; k < 3; ++k) match &= std::abs(rgb[i + k] / 255.0 - color[k]) < 0.25;
      n += match;
    }
    return n;
  };
  const std::vector<double> flat(grid.num_points(), 0.0), raised(grid.num_points(), 0.1);
  const HeightmapLayer layers[] = {{flat.data(), 0}, {raised.data(), 1}};
  const auto& rgb = renderer.RenderFrame(data.get(), state, layers, 0.02);
  ASSERT_EQ(rgb.size(), 160u * 120 * 3);
  EXPECT_GT(count(rgb, config.overlay.command_rgba), 10);
  EXPECT_GT(count(rgb, config.overlay.velocity_rgba), 10);
  EXPECT_GT(count(rgb, config.overlay.heightmap_rgba[0]), 10);
  EXPECT_GT(count(rgb, config.overlay.heightmap_rgba[1]), 10);

  const std::vector<unsigned char> with_overlays = rgb;
  renderer.RenderFrame(data.get(), state, {}, 0.02);
  EXPECT_LT(count(rgb, config.overlay.heightmap_rgba[0]), 3);
  EXPECT_LT(count(rgb, config.overlay.heightmap_rgba[1]), 3);
}

}  // namespace
}  // namespace hmloco
