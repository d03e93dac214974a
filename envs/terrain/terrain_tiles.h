// Height generators of the individual tile types. Every tile is a square of `cells` x `cells`
// heightfield cells whose (cells + 1)^2 nodes are written; local coordinates are relative to the
// tile centre. Every type keeps a flat square platform of edge `config.platform` at the centre,
// and the pyramid types (slopes, stairs) are 0 on the tile edge, so neighbouring tiles meet
// without cliffs:
//   slope_up    a pit: the platform is the bottom, the ground rises outwards at `rise` (m/m);
//   slope_down  a pyramid: the platform is the top, the ground falls outwards;
//   stairs_up   square rings of `tread` rising by `step` outwards (the robot climbs leaving the
//               platform), the outermost ring at 0;
//   stairs_down the same rings falling outwards;
//   rough       uniform noise of peak-to-peak `rough` on a lattice of `rough_cell`, bilinearly
//               interpolated, 0 on the platform;
//   boxes       boxes at uniform positions covering about 35% of the area outside the platform
//               (overlaps keep the taller), footprint edges uniform in [box_size_min,
//               box_size_max], heights uniform in [0.5, 1] x `box`; a box that would touch the
//               platform is drawn again.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "envs/env_config.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {

// Difficulty-scaled parameters of one tile (min + difficulty * (max - min)).
struct TileParams {
  double slope_rise = 0.0;  // m/m
  double rough = 0.0;       // peak-to-peak (m)
  double step = 0.0;        // riser (m)
  double box = 0.0;         // tallest box (m)

  static TileParams At(const TerrainConfig& config, double difficulty);
};

// Writes the heights (m) of one tile into `out` ((cells + 1) x (cells + 1), rows along y, columns
// along x). `seed` drives the random types.
void GenerateTile(TerrainType type, const TerrainConfig& config, const TileParams& params,
                  int cells, double resolution, uint64_t seed, Eigen::Ref<Eigen::MatrixXf> out);

}  // namespace hmloco
