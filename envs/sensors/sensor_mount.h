// Where a sensor sits: a site or camera of the model plus a fixed offset, resolved to ids once.
// The sensor frame is the mount frame composed with the offset.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>

#include "envs/sensors/sensor_config.h"

namespace hmloco {

class SensorMount {
 public:
  // Throws ConfigError(prefix + ".mount.name", ...) if the site or camera does not exist.
  SensorMount(const mjModel* m, const SensorMountConfig& config, const std::string& prefix);

  int body_id() const { return body_id_; }
  // Sensor origin in the frame of the body it is attached to.
  const Eigen::Vector3d& origin_in_body() const { return origin_in_body_; }

  // World pose of the sensor frame from d's kinematics (site_xpos/xmat or cam_xpos/xmat as
  // they are in d). mat is row-major like MuJoCo's: column j = sensor axis j in world.
  void Pose(const mjData* d, mjtNum pos[3], mjtNum mat[9]) const;
  // The same on the model's reference configuration (qpos0), for construction-time checks.
  void ReferencePose(const mjModel* m, mjtNum pos[3], mjtNum mat[9]) const;

 private:
  bool is_camera_ = false;
  int id_ = -1;  // site or camera id
  int body_id_ = -1;
  mjtNum offset_pos_[3] = {0, 0, 0};
  mjtNum offset_mat_[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // sensor axes in the mount frame
  Eigen::Vector3d origin_in_body_ = Eigen::Vector3d::Zero();
};

}  // namespace hmloco
