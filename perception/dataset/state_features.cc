#include "perception/dataset/state_features.h"

#include <cmath>

namespace hmloco {

double YawOf(const Eigen::Quaterniond& quat_w) {
  const Eigen::Matrix3d r = quat_w.toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

void ComputeStateFeatures(const BaseKinematics& base, const Eigen::Vector3d& start_pos_w,
                          double start_yaw, float* out) {
  const Eigen::Matrix3d to_start =
      Eigen::AngleAxisd(-start_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d rel = to_start * (base.pos_w - start_pos_w);
  const Eigen::Matrix3d r_rel = to_start * base.quat_w.normalized().toRotationMatrix();
  for (int i = 0; i < 3; ++i) {
    out[i] = static_cast<float>(base.lin_vel_b[i]);
    out[3 + i] = static_cast<float>(base.ang_vel_b[i]);
    out[6 + i] = static_cast<float>(rel[i]);
    out[9 + i] = static_cast<float>(r_rel(i, 0));
    out[12 + i] = static_cast<float>(r_rel(i, 1));
  }
}

}  // namespace hmloco
