#include "envs/render/follow_camera.h"

#include <cmath>

namespace hmloco {

FollowCamera::FollowCamera(const FollowCameraConfig& config) : config_(config) {
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FREE;
  Apply();
}

void FollowCamera::Reset(const Eigen::Vector3d& base_pos, double base_yaw) {
  lookat_ = base_pos;
  yaw_ = base_yaw;
  Apply();
}

void FollowCamera::Update(const Eigen::Vector3d& base_pos, double base_yaw, double dt) {
  const double tau = config_.time_constant_s;
  const double alpha = tau > 0.0 ? 1.0 - std::exp(-dt / tau) : 1.0;
  lookat_ += alpha * (base_pos - lookat_);
  // Shortest way round, so the camera never spins a full turn at the +-pi seam.
  const double error = std::remainder(base_yaw - yaw_, 2.0 * M_PI);
  yaw_ += alpha * error;
  Apply();
}

void FollowCamera::Apply() {
  camera_.lookat[0] = lookat_.x();
  camera_.lookat[1] = lookat_.y();
  camera_.lookat[2] = lookat_.z() + config_.lookat_height;
  camera_.distance = config_.distance;
  camera_.elevation = config_.elevation_deg;
  camera_.azimuth = config_.azimuth_deg + (config_.follow_yaw ? yaw_ * 180.0 / M_PI : 0.0);
}

}  // namespace hmloco
