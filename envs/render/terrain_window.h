// The terrain a renderer draws: a window of the heightfield around the followed robot instead of
// the whole map, so a frame costs about the same on any map (drawing the whole curriculum map's
// triangles every frame, twice with shadows, cost 871 ms per frame against 77 ms on a plane).
// The window model (BuildWindowSceneModel) shares the physics model's bodies and geoms, so the
// env's mjData draws with it; Follow refills the window when the robot comes within `margin` of
// its edge, and the terrain geom's drawn position is moved to the window's center after each
// scene update (PlaceTerrainGeom).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include "envs/env_config.h"
#include "envs/scene.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {

struct TerrainWindowConfig {
  double size_m = 16.0;   // side of the square window (clamped to the map)
  double margin_m = 4.0;  // refill when the robot is closer than this to the window's edge
};

class TerrainWindow {
 public:
  // `terrain` must outlive the window. Throws as BuildSceneModel does.
  TerrainWindow(const RobotConfig& robot, const SimConfig& sim, const TerrainMap& terrain,
                const TerrainWindowConfig& config = {});

  const mjModel* model() const { return model_.get(); }
  int hfield_id() const { return hfield_id_; }
  // Centers the window on (x, y) (world, m) unless the robot is still more than the margin inside
  // it; the window stays within the map. Returns true when the heights changed: then upload them
  // (OffscreenRenderer::UploadHeightfield) before the next render. The first call always fills.
  bool Follow(double x, double y);
  // Moves the drawn terrain geom of `scene` (after mjv_updateScene) to the window's center.
  void PlaceTerrainGeom(mjvScene* scene) const;

  // The window's first map row and column and its size in cells.
  int row0() const { return row0_; }
  int col0() const { return col0_; }
  int nrow() const { return nrow_; }
  int ncol() const { return ncol_; }
  // World position of the window's center (m).
  Eigen::Vector2d center() const { return center_; }

 private:
  const TerrainMap& terrain_;
  TerrainWindowConfig config_;
  MjModelPtr model_;
  int geom_id_ = -1, hfield_id_ = -1;
  int nrow_ = 0, ncol_ = 0;
  int row0_ = -1, col0_ = -1;  // -1: not filled yet
  double dx_ = 0, dy_ = 0;     // cell spacing along x (columns) and y (rows)
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
};

}  // namespace hmloco
