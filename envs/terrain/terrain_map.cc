#include "envs/terrain/terrain_map.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>

#include "envs/terrain/terrain_tiles.h"
#include "envs/terrain/uniform_rng.h"

namespace hmloco {
namespace {

struct TypeName {
  TerrainType type;
  const char* name;
};
constexpr TypeName kTypeNames[] = {
    {TerrainType::kFlat, "flat"},
    {TerrainType::kSlopeUp, "slope_up"},
    {TerrainType::kSlopeDown, "slope_down"},
    {TerrainType::kRough, "rough"},
    {TerrainType::kStairsUp, "stairs_up"},
    {TerrainType::kStairsDown, "stairs_down"},
    {TerrainType::kBoxes, "boxes"},
};

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void RequirePositive(double v, const char* field) {
  if (!(v > 0.0)) throw ConfigError(std::string("terrain.") + field, "must be > 0, got " + Num(v));
}

void RequireNonNegative(double v, const char* field) {
  if (!(v >= 0.0)) {
    throw ConfigError(std::string("terrain.") + field, "must be >= 0, got " + Num(v));
  }
}

void RequireRange(double lo, double hi, const char* lo_field, const char* hi_field) {
  RequireNonNegative(lo, lo_field);
  RequireNonNegative(hi, hi_field);
  if (lo > hi) {
    throw ConfigError(std::string("terrain.") + lo_field,
                      Num(lo) + " is greater than " + hi_field + " = " + Num(hi));
  }
}

void Validate(const TerrainConfig& c) {
  if (c.num_levels < 1) {
    throw ConfigError("terrain.num_levels", "must be >= 1, got " + std::to_string(c.num_levels));
  }
  if (c.types.empty()) throw ConfigError("terrain.types", "at least one terrain type is needed");
  RequirePositive(c.tile_size, "tile_size");
  RequirePositive(c.resolution, "resolution");
  if (c.tile_size < 2.0 * c.resolution) {
    throw ConfigError("terrain.tile_size",
                      Num(c.tile_size) + " is smaller than two cells of " + Num(c.resolution));
  }
  RequireNonNegative(c.border, "border");
  RequireNonNegative(c.platform, "platform");
  if (c.platform > c.tile_size) {
    throw ConfigError("terrain.platform",
                      Num(c.platform) + " is larger than tile_size " + Num(c.tile_size));
  }
  RequireRange(c.slope_rise_min, c.slope_rise_max, "slope_rise_min", "slope_rise_max");
  RequireRange(c.rough_min, c.rough_max, "rough_min", "rough_max");
  RequirePositive(c.rough_cell, "rough_cell");
  RequireRange(c.step_min, c.step_max, "step_min", "step_max");
  RequirePositive(c.tread, "tread");
  RequireRange(c.box_min, c.box_max, "box_min", "box_max");
  RequirePositive(c.box_size_min, "box_size_min");
  RequireRange(c.box_size_min, c.box_size_max, "box_size_min", "box_size_max");
  if (c.max_init_level < 0) {
    throw ConfigError("terrain.max_init_level",
                      "must be >= 0, got " + std::to_string(c.max_init_level));
  }
  if (!c.type_shares.empty()) {
    if (c.type_shares.size() != c.types.size()) {
      throw ConfigError("terrain.type_shares",
                        "has " + std::to_string(c.type_shares.size()) + " entries for " +
                            std::to_string(c.types.size()) +
                            " terrain.types (one share per type, or [] for equal shares)");
    }
    int total = 0;
    for (int share : c.type_shares) {
      if (share < 0) {
        throw ConfigError("terrain.type_shares", "must be >= 0, got " + std::to_string(share));
      }
      total += share;
    }
    if (total == 0) throw ConfigError("terrain.type_shares", "are all zero");
  }
}

}  // namespace

TerrainType TerrainTypeFromName(const std::string& name) {
  for (const TypeName& t : kTypeNames) {
    if (name == t.name) return t.type;
  }
  std::string known;
  for (const TypeName& t : kTypeNames) known += std::string(known.empty() ? "" : ", ") + t.name;
  throw ConfigError("terrain.types", "unknown terrain type '" + name + "'; known: " + known);
}

const char* TerrainTypeName(TerrainType type) {
  for (const TypeName& t : kTypeNames) {
    if (t.type == type) return t.name;
  }
  return "unknown";
}

std::vector<std::string> AllTerrainTypeNames() {
  std::vector<std::string> names;
  for (const TypeName& t : kTypeNames) names.emplace_back(t.name);
  return names;
}

// Layout: levels along world x (level 0 at the most negative x), types along world y (column 0
// at the most negative y), a flat border of `border` around the tiles, the whole grid centred on
// the world origin. Tile and border sizes are rounded to whole cells: the tile holds
// round(tile_size / resolution) cells and resolution() is tile_size / that count.
TerrainMap::TerrainMap(const TerrainConfig& config) {
  if (config.mode == "plane") {
    is_plane_ = true;
    num_levels_ = 1;
    types_ = {TerrainType::kFlat};
    tile_size_ = config.tile_size;
    resolution_ = config.resolution;
    return;
  }
  if (config.mode != "curriculum") {
    throw ConfigError("terrain.mode",
                      "unknown mode '" + config.mode + "'; known: plane, curriculum");
  }
  Validate(config);
  is_plane_ = false;
  num_levels_ = config.num_levels;
  for (const std::string& name : config.types) types_.push_back(TerrainTypeFromName(name));

  cells_per_tile_ =
      std::max(2, static_cast<int>(std::lround(config.tile_size / config.resolution)));
  resolution_ = config.tile_size / cells_per_tile_;
  inv_resolution_ = 1.0 / resolution_;
  tile_size_ = config.tile_size;
  border_cells_ = static_cast<int>(std::lround(config.border / resolution_));
  border_ = border_cells_ * resolution_;

  const int ncol = num_levels_ * cells_per_tile_ + 2 * border_cells_ + 1;  // along x
  const int nrow = num_types() * cells_per_tile_ + 2 * border_cells_ + 1;  // along y
  half_x_ = 0.5 * (ncol - 1) * resolution_;
  half_y_ = 0.5 * (nrow - 1) * resolution_;
  heights_.setZero(nrow, ncol);

  for (int level = 0; level < num_levels_; ++level) {
    const double difficulty = num_levels_ > 1 ? static_cast<double>(level) / (num_levels_ - 1) : 0;
    const TileParams params = TileParams::At(config, difficulty);
    for (int column = 0; column < num_types(); ++column) {
      // One random stream per tile: a tile's shape does not depend on the other tiles.
      const uint64_t seed = MixSeed(config.seed, static_cast<uint64_t>(level) * 1000 + column);
      GenerateTile(types_[column], config, params, cells_per_tile_, resolution_, seed,
                   heights_.block(border_cells_ + column * cells_per_tile_,
                                  border_cells_ + level * cells_per_tile_, cells_per_tile_ + 1,
                                  cells_per_tile_ + 1));
    }
  }
  min_height_ = heights_.minCoeff();
  max_height_ = heights_.maxCoeff();
}

// MuJoCo 2.2.2 splits heightfield cell (r, c) along the diagonal from node (r, c) to node
// (r + 1, c + 1) into two triangles, in collision (mjc_ConvexHField sends the prism vertices in
// the order (r+1, c), (r, c), (r+1, c+1), (r, c+1), ...) and in mj_rayHfield alike; the
// surface is linear on each triangle. tests/envs/terrain_test.cc checks this against mj_ray and
// against contacts.
double TerrainMap::Height(double x, double y) const {
  if (is_plane_) return 0.0;
  const double fx = (x + half_x_) * inv_resolution_;
  const double fy = (y + half_y_) * inv_resolution_;
  const int ncol = static_cast<int>(heights_.cols()), nrow = static_cast<int>(heights_.rows());
  if (!(fx >= 0.0 && fy >= 0.0 && fx <= ncol - 1 && fy <= nrow - 1)) return 0.0;  // NaN too
  const int c = std::min(static_cast<int>(fx), ncol - 2);
  const int r = std::min(static_cast<int>(fy), nrow - 2);
  const double u = fx - c, v = fy - r;
  const float* node = heights_.data() + static_cast<ptrdiff_t>(c) * nrow + r;  // (r, c)
  const double h00 = node[0], h_next_y = node[1], h_next_x = node[nrow], h11 = node[nrow + 1];
  // Triangle (r, c), (r, c + 1), (r + 1, c + 1) where u >= v, else (r, c), (r + 1, c),
  // (r + 1, c + 1); selected without a branch (the side is random from point to point).
  const bool next_x_side = u >= v;
  const double corner = next_x_side ? h_next_x : h_next_y;
  const double along = next_x_side ? u : v, across = next_x_side ? v : u;
  return h00 + along * (corner - h00) + across * (h11 - corner);
}

Eigen::Vector2d TerrainMap::TileCenter(int level, int column) const {
  if (is_plane_) return Eigen::Vector2d::Zero();
  return Eigen::Vector2d(-half_x_ + border_ + (level + 0.5) * tile_size_,
                         -half_y_ + border_ + (column + 0.5) * tile_size_);
}

bool TerrainMap::TileAt(double x, double y, int* level, int* column) const {
  if (is_plane_) {
    *level = 0;
    *column = 0;
    return true;
  }
  const double gx = (x + half_x_ - border_) / tile_size_;
  const double gy = (y + half_y_ - border_) / tile_size_;
  if (!(gx >= 0.0 && gy >= 0.0 && gx < num_levels_ && gy < num_types())) return false;
  *level = static_cast<int>(gx);
  *column = static_cast<int>(gy);
  return true;
}

}  // namespace hmloco
