#include "envs/sensors/sensor_mount.h"

#include <cmath>

#include "envs/scene.h"

namespace hmloco {

SensorMount::SensorMount(const mjModel* m, const SensorMountConfig& config,
                         const std::string& prefix) {
  ValidateMountConfig(config, prefix);
  is_camera_ = config.kind == "camera";
  id_ = mj_name2id(m, is_camera_ ? mjOBJ_CAMERA : mjOBJ_SITE, config.name.c_str());
  if (id_ < 0) {
    throw ConfigError(prefix + ".mount.name",
                      "no " + config.kind + " named '" + config.name + "' in the model");
  }
  body_id_ = is_camera_ ? m->cam_bodyid[id_] : m->site_bodyid[id_];
  for (int i = 0; i < 3; ++i) offset_pos_[i] = config.pos_offset[i];
  // Extrinsic roll-pitch-yaw: R = Rz(yaw) * Ry(pitch) * Rx(roll).
  const double cr = std::cos(config.rpy_offset[0]), sr = std::sin(config.rpy_offset[0]);
  const double cp = std::cos(config.rpy_offset[1]), sp = std::sin(config.rpy_offset[1]);
  const double cy = std::cos(config.rpy_offset[2]), sy = std::sin(config.rpy_offset[2]);
  const mjtNum r[9] = {cy * cp,
                       cy * sp * sr - sy * cr,
                       cy * sp * cr + sy * sr,
                       sy * cp,
                       sy * sp * sr + cy * cr,
                       sy * sp * cr - cy * sr,
                       -sp,
                       cp * sr,
                       cp * cr};
  mju_copy(offset_mat_, r, 9);
  // Origin in the body frame: mount pos + mount rotation * offset.
  const mjtNum* mpos = is_camera_ ? m->cam_pos + 3 * id_ : m->site_pos + 3 * id_;
  const mjtNum* mquat = is_camera_ ? m->cam_quat + 4 * id_ : m->site_quat + 4 * id_;
  mjtNum rotated[3];
  mju_rotVecQuat(rotated, offset_pos_, mquat);
  origin_in_body_ =
      Eigen::Vector3d(mpos[0] + rotated[0], mpos[1] + rotated[1], mpos[2] + rotated[2]);
}

void SensorMount::Pose(const mjData* d, mjtNum pos[3], mjtNum mat[9]) const {
  const mjtNum* mpos = is_camera_ ? d->cam_xpos + 3 * id_ : d->site_xpos + 3 * id_;
  const mjtNum* mmat = is_camera_ ? d->cam_xmat + 9 * id_ : d->site_xmat + 9 * id_;
  mjtNum rotated[3];
  mju_mulMatVec(rotated, mmat, offset_pos_, 3, 3);
  mju_add3(pos, mpos, rotated);
  mju_mulMatMat(mat, mmat, offset_mat_, 3, 3, 3);
}

void SensorMount::ReferencePose(const mjModel* m, mjtNum pos[3], mjtNum mat[9]) const {
  MjDataPtr d(mj_makeData(m));
  mj_kinematics(m, d.get());
  if (is_camera_) mj_camlight(m, d.get());
  Pose(d.get(), pos, mat);
}

}  // namespace hmloco
