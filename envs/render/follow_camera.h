// A camera that follows the robot's base: it looks at the (low-pass filtered) base position
// from a fixed distance and elevation, and from an azimuth either fixed in the world or relative
// to the (filtered) base yaw. Filtering keeps the gait's sway out of the video.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

namespace hmloco {

struct FollowCameraConfig {
  double distance = 3.0;       // m from the look-at point
  double elevation_deg = -20;  // negative: looking down
  // MuJoCo convention: the direction the camera looks, counter-clockwise from +x. With
  // follow_yaw it is relative to the base heading (0: from straight behind).
  double azimuth_deg = 45;
  bool follow_yaw = true;
  double lookat_height = -0.2;   // look-at point relative to the base height (m)
  double time_constant_s = 0.3;  // low-pass of position and yaw; 0 follows rigidly
};

class FollowCamera {
 public:
  explicit FollowCamera(const FollowCameraConfig& config);

  // Jumps to the base (start of a rollout, after a reset teleports the robot).
  void Reset(const Eigen::Vector3d& base_pos, double base_yaw);
  // Moves towards the base over dt seconds.
  void Update(const Eigen::Vector3d& base_pos, double base_yaw, double dt);

  mjvCamera* camera() { return &camera_; }
  const Eigen::Vector3d& lookat() const { return lookat_; }

 private:
  void Apply();

  FollowCameraConfig config_;
  mjvCamera camera_;
  Eigen::Vector3d lookat_ = Eigen::Vector3d::Zero();
  double yaw_ = 0.0;  // filtered base yaw (rad), unwrapped
};

}  // namespace hmloco
