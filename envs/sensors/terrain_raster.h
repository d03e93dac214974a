// The terrain as a pinhole camera sees it, by rasterization instead of one ray march per pixel:
// the grid's triangles in the camera's view (MuJoCo 2.2.2's two per cell, as TerrainGrid) are
// projected once per frame and each pixel centre a triangle covers gets the exact depth of the
// triangle's plane along that pixel's ray, the nearest kept (a z-buffer). So a pixel reads what
// TerrainGrid::Intersect along its ray gives, at a cost that grows with the triangles in view
// (a few thousand at the default 3 m range) instead of with rays x cells walked.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "envs/sensors/terrain_grid.h"

namespace hmloco {

// Pixel centre (col, row) looks along (x_n, y_n, -1) in the camera frame with
// x_n = (col + 0.5 - width / 2) / fx, y_n = -(row + 0.5 - height / 2) / fy (DepthCamera's rays).
struct PinholeIntrinsics {
  int width = 0, height = 0;
  double fx = 1.0, fy = 1.0;
};

// Per-camera buffers of the rasterizer (the grid itself is shared read-only by all envs).
struct TerrainRasterScratch {
  std::vector<double> cam;     // (3 x vertices) camera-frame vertex positions of the window
  std::vector<double> sx, sy;  // (vertices) projected pixel coordinates (valid where z > near)
  std::vector<double> xn, yn;  // (width), (height) the pixel rays' x_n per column, y_n per row
};

// Axial depth (along the optical axis: -z of the camera frame) of the terrain at every pixel
// centre of a camera at `pos` whose axes are the columns of the row-major `mat` (MuJoCo's
// convention: it looks along -z, +y up), column-major (index col * height + row); +inf where the
// pixel sees no terrain within axial depth max_depth. Terrain nearer than 1e-4 m along the axis
// is not drawn. A plane terrain is intersected per pixel.
void RenderTerrainDepth(const TerrainGrid& terrain, const mjtNum pos[3], const mjtNum mat[9],
                        const PinholeIntrinsics& camera, double max_depth,
                        TerrainRasterScratch* scratch, float* depth);

}  // namespace hmloco
