#include "envs/heightmap/heightmap_grid.h"

#include <cmath>
#include <sstream>

namespace hmloco {
namespace {

int PointsAlong(double extent, double resolution, const char* field) {
  if (!(extent > 0.0)) {
    std::ostringstream s;
    s << "must be > 0, got " << extent;
    throw ConfigError(std::string("heightmap.") + field, s.str());
  }
  return static_cast<int>(std::lround(extent / resolution)) + 1;
}

}  // namespace

HeightmapGrid HeightmapGrid::FromConfig(const HeightmapConfig& config) {
  if (!(config.resolution > 0.0)) {
    std::ostringstream s;
    s << "must be > 0, got " << config.resolution;
    throw ConfigError("heightmap.resolution", s.str());
  }
  HeightmapGrid grid;
  grid.resolution = config.resolution;
  grid.nx = PointsAlong(config.length, config.resolution, "length");
  grid.ny = PointsAlong(config.width, config.resolution, "width");
  // The spanned extents: the configured ones rounded to whole cells.
  grid.length = (grid.nx - 1) * config.resolution;
  grid.width = (grid.ny - 1) * config.resolution;
  grid.offset_x = config.offset_x;
  grid.points.resize(2, grid.num_points());
  for (int iy = 0; iy < grid.ny; ++iy) {
    for (int ix = 0; ix < grid.nx; ++ix) {
      grid.points(0, iy * grid.nx + ix) =
          config.offset_x + (ix - 0.5 * (grid.nx - 1)) * grid.resolution;
      grid.points(1, iy * grid.nx + ix) = (iy - 0.5 * (grid.ny - 1)) * grid.resolution;
    }
  }
  return grid;
}

}  // namespace hmloco
