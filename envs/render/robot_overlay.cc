#include "envs/render/robot_overlay.h"

#include <cmath>

namespace hmloco {

int AddVelocityArrows(mjvScene* scene, const RobotState& state, const RobotOverlayConfig& config) {
  const Eigen::Vector3d start = state.base_pos_w + Eigen::Vector3d(0, 0, config.arrow_height);
  const double c = std::cos(state.base_yaw), s = std::sin(state.base_yaw);
  const VelocityCommand& cmd = state.command;
  const Eigen::Vector3d command_w(c * cmd.vx - s * cmd.vy, s * cmd.vx + c * cmd.vy, 0.0);
  Eigen::Vector3d velocity_w = state.base_quat_w * state.base_lin_vel_b;
  velocity_w.z() = 0.0;
  int added = 0;
  added += AddArrow(scene, start, start + config.arrow_scale * command_w, config.arrow_width,
                    config.command_rgba);
  added += AddArrow(scene, start, start + config.arrow_scale * velocity_w, config.arrow_width,
                    config.velocity_rgba);
  return added;
}

void HeightmapPointsWorld(const HeightmapGrid& grid, double base_offset,
                          const Eigen::Vector3d& base_pos, double base_yaw, const double* values,
                          Eigen::Matrix3Xd* points) {
  const int n = grid.num_points();
  points->resize(3, n);  // no reallocation once sized
  const double c = std::cos(base_yaw), s = std::sin(base_yaw);
  const double z0 = base_pos.z() - base_offset;
  for (int i = 0; i < n; ++i) {
    const double lx = grid.points(0, i), ly = grid.points(1, i);
    points->col(i) << base_pos.x() + c * lx - s * ly, base_pos.y() + s * lx + c * ly,
        values[i] + z0;
  }
}

}  // namespace hmloco
