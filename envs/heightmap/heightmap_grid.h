// The robot-centric heightmap grid: points in the robot's yaw-aligned frame.
// Points per axis = round(extent / resolution) + 1; the grid is centred at (offset_x, 0).
// Point order: x-major rows are NOT used; index = iy * nx + ix with ix along x (forward) and iy
// along y (left), ix = 0 at the rear edge, iy = 0 at the right edge.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "envs/env_config.h"

namespace hmloco {

struct HeightmapGrid {
  int nx = 0, ny = 0;
  // length and width are the spanned extents, (nx - 1) and (ny - 1) times the resolution.
  double resolution = 0.0, length = 0.0, width = 0.0, offset_x = 0.0;
  Eigen::Matrix2Xd points;  // (2 x num_points) local (x, y) of each point

  int num_points() const { return nx * ny; }
  // Throws ConfigError("heightmap.<field>", ...) for non-positive extents or resolution.
  static HeightmapGrid FromConfig(const HeightmapConfig& config);
};

}  // namespace hmloco
