// The generated terrain: a grid of square tiles (rows = difficulty levels, columns = types) stored
// as one height grid that becomes a MuJoCo heightfield, or an infinite plane. Height() is the
// ground-truth query: it interpolates the grid exactly as MuJoCo's heightfield collision does
// (two triangles per cell), so it agrees with what the physics collides with.
// Layout: levels along world x (level 0 at the lowest x), types along world y (column 0 at the
// lowest y), a flat border around the tiles, all centred on the world origin. In plane mode
// there is one level and one (flat) column, TileCenter is the origin and TileAt always succeeds.
#pragma once

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "envs/env_config.h"

namespace hmloco {

enum class TerrainType { kFlat, kSlopeUp, kSlopeDown, kRough, kStairsUp, kStairsDown, kBoxes };

// Name <-> type; throws ConfigError("terrain.types", ...) for an unknown name.
TerrainType TerrainTypeFromName(const std::string& name);
const char* TerrainTypeName(TerrainType type);
std::vector<std::string> AllTerrainTypeNames();

class TerrainMap {
 public:
  // Builds the terrain described by `config` (validated; throws ConfigError). Seeded by
  // config.seed: the same config gives the same heights bit for bit.
  explicit TerrainMap(const TerrainConfig& config);

  bool is_plane() const { return is_plane_; }
  int num_levels() const { return num_levels_; }
  int num_types() const { return static_cast<int>(types_.size()); }
  TerrainType type_of_column(int column) const { return types_[column]; }
  double tile_size() const { return tile_size_; }

  // Heightfield layout, as MuJoCo's: heights_(row, col), row along y, col along x; the grid spans
  // [-half_x, half_x] x [-half_y, half_y] around the world origin.
  int nrow() const { return static_cast<int>(heights_.rows()); }
  int ncol() const { return static_cast<int>(heights_.cols()); }
  double half_x() const { return half_x_; }
  double half_y() const { return half_y_; }
  double resolution() const { return resolution_; }
  double min_height() const { return min_height_; }
  double max_height() const { return max_height_; }
  const Eigen::MatrixXf& heights() const { return heights_; }  // (nrow x ncol), metres

  // Terrain height (m) at world (x, y); outside the grid the border height (0).
  double Height(double x, double y) const;

  // Centre of tile (level, column) in world coordinates (x, y), and the terrain height there.
  Eigen::Vector2d TileCenter(int level, int column) const;
  // Tile (level, column) containing world (x, y); false if outside the tile grid.
  bool TileAt(double x, double y, int* level, int* column) const;

 private:
  bool is_plane_ = true;
  int num_levels_ = 1;
  std::vector<TerrainType> types_;
  double tile_size_ = 8.0;
  double resolution_ = 0.05;
  double inv_resolution_ = 20.0;
  double border_ = 0.0;
  int cells_per_tile_ = 0;  // heightfield cells along a tile edge
  int border_cells_ = 0;
  double half_x_ = 0.0, half_y_ = 0.0;
  double min_height_ = 0.0, max_height_ = 0.0;
  Eigen::MatrixXf heights_;  // (nrow x ncol)
};

}  // namespace hmloco
