// TerrainWindow: the window holds the map's heights around the robot (the physics model's
// normalization), refills only when the robot nears its edge, stays inside the map, and a
// rendered frame sees the same terrain depth as the whole-map model wherever the window covers
// the view.
#include "envs/render/terrain_window.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "envs/render/offscreen_renderer.h"

namespace hmloco {
namespace {

TerrainMap StairsAndRough() {
  TerrainConfig tc;
  tc.types = {"rough", "stairs_up", "boxes"};
  tc.num_levels = 4;
  tc.tile_size = 4;
  tc.seed = 3;
  return TerrainMap(tc);
}

RobotConfig TinyRobot() {
  RobotConfig robot;
  robot.mjcf = "tests/data/tiny_robot.xml";
  return robot;
}

// The height the window's model stores at window cell (i, j), in metres.
double WindowHeight(const TerrainWindow& w, const TerrainMap& terrain, int i, int j) {
  const mjModel* m = w.model();
  const float* data = m->hfield_data + m->hfield_adr[w.hfield_id()];
  return terrain.min_height() + data[i * w.ncol() + j] * HeightfieldElevation(terrain);
}

TEST(TerrainWindow, HoldsTheMapsHeightsAroundTheRobotAndRefillsOnlyNearItsEdge) {
  const TerrainMap terrain = StairsAndRough();
  TerrainWindow window(TinyRobot(), SimConfig(), terrain, {4.0, 1.0});
  ASSERT_LT(window.ncol(), terrain.ncol());
  EXPECT_NEAR((window.ncol() - 1) * terrain.resolution(), 4.0, terrain.resolution());
  ASSERT_TRUE(window.Follow(1.0, -2.0));
  EXPECT_NEAR(window.center().x(), 1.0, terrain.resolution());
  EXPECT_NEAR(window.center().y(), -2.0, terrain.resolution());
  double worst = 0;
  for (int i = 0; i < window.nrow(); ++i) {
    for (int j = 0; j < window.ncol(); ++j) {
      const double h = terrain.heights()(window.row0() + i, window.col0() + j);
      worst = std::max(worst, std::abs(WindowHeight(window, terrain, i, j) - h));
    }
  }
  EXPECT_LT(worst, 1e-5);  // float storage of normalized heights
  EXPECT_FALSE(window.Follow(1.5, -2.5));  // 0.5 m away, 1.5 m inside the edge: no refill
  EXPECT_TRUE(window.Follow(2.2, -2.0));   // within the 1 m margin of the edge
  EXPECT_NEAR(window.center().x(), 2.2, terrain.resolution());
  // At the map's corner the window stays inside the map.
  window.Follow(terrain.half_x() + 5, terrain.half_y() + 5);
  EXPECT_EQ(window.col0() + window.ncol(), terrain.ncol());
  EXPECT_EQ(window.row0() + window.nrow(), terrain.nrow());
  EXPECT_FALSE(window.Follow(terrain.half_x() + 6, terrain.half_y() + 6));  // clamped: same cells
}

TEST(TerrainWindow, AFrameSeesTheSameTerrainAsTheWholeMap) {
  const TerrainMap terrain = StairsAndRough();
  const MjModelPtr full = BuildSceneModel(TinyRobot(), SimConfig(), terrain);
  TerrainWindow window(TinyRobot(), SimConfig(), terrain, {6.0, 1.5});
  MjDataPtr data(mj_makeData(full.get()));
  mj_forward(full.get(), data.get());
  RenderConfig rc;
  rc.width = 80;
  rc.height = 60;
  rc.geom_groups = 0b1;  // the terrain only
  rc.site_groups = 0;
  rc.shadows = rc.reflections = rc.skybox = false;
  OffscreenRenderer whole(full.get(), rc), windowed(window.model(), rc);
  // Looking down from 3 m onto (2, 3): a 3.5 m wide view, inside the 6 m window.
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  cam.lookat[0] = 2.0;
  cam.lookat[1] = 3.0;
  cam.lookat[2] = terrain.Height(2.0, 3.0);
  cam.distance = 3.0;
  cam.azimuth = 30;
  cam.elevation = -70;
  std::vector<float> a(80 * 60), b(80 * 60);
  whole.UpdateScene(data.get(), &cam);
  whole.Render();
  whole.ReadPixels(nullptr, a.data());
  if (window.Follow(2.0, 3.0)) windowed.UploadHeightfield(window.hfield_id());
  windowed.UpdateScene(data.get(), &cam);
  window.PlaceTerrainGeom(windowed.scene());
  windowed.Render();
  windowed.ReadPixels(nullptr, b.data());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(double(a[i]) - b[i]));
  EXPECT_LT(worst, 0.01) << "depth differs by up to " << worst << " m";
  // Without moving the geom the window would be drawn at the map's center: a different view.
  windowed.UpdateScene(data.get(), &cam);
  windowed.Render();
  windowed.ReadPixels(nullptr, b.data());
  worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(double(a[i]) - b[i]));
  EXPECT_GT(worst, 0.05);
}

}  // namespace
}  // namespace hmloco
