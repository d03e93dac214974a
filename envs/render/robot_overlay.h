// What a rollout video shows beside the robot: the commanded and the actual planar base
// velocity as arrows above the robot, and heightmap layers as small spheres at the heights they
// report. Up to two heightmap colors (e.g. the policy's noisy or EDS-predicted heights against
// the ground truth).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>

#include "envs/heightmap/heightmap_grid.h"
#include "envs/render/overlay_geoms.h"
#include "envs/robot_state.h"

namespace hmloco {

struct RobotOverlayConfig {
  double arrow_scale = 1.0;     // arrow length per m/s
  double arrow_width = 0.02;    // shaft radius (m)
  double arrow_height = 0.6;    // arrows start this far above the base (above the head)
  double point_radius = 0.015;  // heightmap sphere radius (m)
  Rgba command_rgba = {0.1f, 0.85f, 0.1f, 1.0f};                       // green: commanded velocity
  Rgba velocity_rgba = {0.15f, 0.35f, 1.0f, 1.0f};                     // blue: actual base velocity
  std::array<Rgba, 2> heightmap_rgba = {{{1.0f, 0.55f, 0.0f, 1.0f},    // orange: layer 0
                                         {0.0f, 0.85f, 0.9f, 1.0f}}};  // cyan: layer 1
};

// The commanded (vx, vy), rotated from the yaw frame into the world, and the actual base
// velocity (xy of the world-frame base velocity), both drawn from base + arrow_height. Returns
// the number of geoms added (an arrow under 1 mm, e.g. a standing command, is not drawn).
int AddVelocityArrows(mjvScene* scene, const RobotState& state, const RobotOverlayConfig& config);

// World positions (3 x num_points) of a heightmap's values (num_points), inverting the
// heightmap's definition (envs/env_config.h HeightmapConfig): point (x, y) of the grid rotated by
// the base yaw about the base, z = value + base_z - base_offset.
void HeightmapPointsWorld(const HeightmapGrid& grid, double base_offset,
                          const Eigen::Vector3d& base_pos, double base_yaw, const double* values,
                          Eigen::Matrix3Xd* points);

}  // namespace hmloco
