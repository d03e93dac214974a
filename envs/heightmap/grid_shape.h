// The heightmap grid's point counts as every consumer carries them (the dataset layout, the EDS
// model, the metrics, the mirror maps): one struct, filled from the env's HeightmapGrid or from a
// file, never defaulted to a particular grid. Point index = iy * nx + ix
// (envs/heightmap/heightmap_grid.h).
#pragma once

namespace hmloco {

struct GridShape {
  int nx = 0, ny = 0;
  int num_points() const { return nx * ny; }
  bool operator==(const GridShape& o) const { return nx == o.nx && ny == o.ny; }
  bool operator!=(const GridShape& o) const { return !(*this == o); }
};

}  // namespace hmloco
