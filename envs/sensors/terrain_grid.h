// The terrain as the sensors' rays see it: a plane, or a height grid intersected exactly as
// MuJoCo 2.2.2's heightfield (two triangles per cell, diagonal from (row, col) to
// (row + 1, col + 1)), walked cell by cell along the ray instead of mj_ray's scan over every
// cell of the ray's bounding box (mj_ray: 4-20 us for a shallow ray on a large heightfield).
// Built once and shared read-only by all envs' sensors.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "envs/terrain/terrain_map.h"

namespace hmloco {

class TerrainGrid {
 public:
  // Reads the plane or heightfield geom `geom_id` of m. The geom must belong to the world body
  // and, if a heightfield, be axis-aligned (no rotation). Throws ConfigError(config_path, ...).
  TerrainGrid(const mjModel* m, int geom_id, const std::string& config_path = "terrain");
  // The terrain's own grid, with TerrainMap's layout (heights in world metres, centred on the
  // world origin), or the plane z = 0 when map.is_plane().
  explicit TerrainGrid(const TerrainMap& map);

  bool is_plane() const { return is_plane_; }
  int nrow() const { return nrow_; }
  int ncol() const { return ncol_; }
  // Heightfield layout: point (row r, col c) lies at world (x0 + c dx, y0 + r dy, height(r, c)).
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  double dx() const { return dx_; }
  double dy() const { return dy_; }
  float height(int r, int c) const { return H(r, c); }

  // Nearest intersection distance t in [0, max_dist] of origin + t * dir with the terrain, or -1.
  // dir need not be unit (t is then in units of |dir|). Triangles are two-sided, as in MuJoCo.
  double Intersect(const mjtNum origin[3], const mjtNum dir[3], double max_dist) const;

  // True when origin + t * dir surely meets the terrain at some t <= max_dist, found without
  // walking cells: the origin is above the surface and, by max_dist, the ray passes below the
  // grid's or a region's lowest corner (the bounds the walk keeps) at a point inside it, so it
  // has crossed the surface. False says nothing (the ray may still hit). A plane is
  // intersected exactly.
  bool SurelyHits(const mjtNum origin[3], const mjtNum dir[3], double max_dist) const;

  // Surface height at world (x, y) on the grid's triangles; the plane's height for a plane;
  // NaN outside a heightfield's extent.
  double Height(double x, double y) const;

 private:
  // Two levels of height bounds over the cells: blocks of kBlock x kBlock cells, and regions of
  // kRegion x kRegion blocks (64 x 64 cells, 3.2 m at 5 cm) that a long LiDAR ray crosses in a
  // few steps instead of one per block.
  static constexpr int kBlock = 8;   // cells per block side
  static constexpr int kRegion = 8;  // blocks per region side

  void Finish();  // heights range and block bounds from heights_
  double IntersectGrid(const mjtNum origin[3], const mjtNum dir[3], double max_dist) const;
  float H(int r, int c) const { return heights_[static_cast<size_t>(r) * ncol_ + c]; }

  bool is_plane_ = true;
  // Plane: the geom's frame and size as mju_rayGeom takes them.
  mjtNum plane_pos_[3] = {0, 0, 0};
  mjtNum plane_mat_[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  mjtNum plane_size_[3] = {0, 0, 0};
  // Heightfield: corner (row 0, col 0) at world (x0_, y0_), cell size (dx_, dy_).
  int nrow_ = 0, ncol_ = 0;
  double x0_ = 0.0, y0_ = 0.0, dx_ = 1.0, dy_ = 1.0;
  float zmin_ = 0.0f, zmax_ = 0.0f;
  std::vector<float> heights_;  // (nrow x ncol) row-major, world z (m); row along y
  int nbrow_ = 0, nbcol_ = 0;
  std::vector<float> block_min_;  // (nbrow x nbcol) row-major: min corner height per block
  std::vector<float> block_max_;  // (nbrow x nbcol) row-major: max corner height per block
  int nrrow_ = 0, nrcol_ = 0;
  std::vector<float> region_min_;  // (nrrow x nrcol) row-major: min of its blocks' minima
  std::vector<float> region_max_;  // (nrrow x nrcol) row-major: max of its blocks' maxima
};

}  // namespace hmloco
