// Re-expresses a robot-centric heightmap taken at one base pose in the grid at another pose: a
// held prediction (the EDS runs at the sensor frame rate, the policy at the control rate) stays
// on the ground it described while the robot walks over it.
#pragma once

#include <Eigen/Core>

#include "envs/heightmap/heightmap_grid.h"

namespace hmloco {

// A planar base pose: world position and yaw, the frame the grid's points are expressed in.
struct PlanarPose {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double yaw = 0.0;
};

// out[i] = `held` (grid values taken at pose `from`, point order of grid.points) sampled
// bilinearly at the world point of grid point i at pose `to`. Points beyond the held grid take
// its nearest edge value (what lies there was not seen). Identical poses copy `held` exactly.
void WarpHeightmap(const HeightmapGrid& grid, const float* held, const PlanarPose& from,
                   const PlanarPose& to, double* out);

}  // namespace hmloco
