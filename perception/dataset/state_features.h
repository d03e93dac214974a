// The 15-d robot state of the perception dataset and the EDS input, one function so the dataset
// writer and the closed-loop EDS source compute it the same way:
//   [0..2]   base linear velocity, base frame (m/s)
//   [3..5]   base angular velocity, base frame (rad/s)
//   [6..8]   base position relative to the sequence start, in the start's yaw-aligned frame (m)
//   [9..11]  first column of R_rel, [12..14] second column, R_rel = Rz(-start_yaw) * R_world_base
//            (roll and pitch absolute w.r.t. gravity, yaw relative to the sequence start)
// Relative position and yaw make the features invariant to where on the terrain a sequence runs.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hmloco {

inline constexpr int kDatasetStateDim = 15;

// The base's kinematics at one frame.
struct BaseKinematics {
  Eigen::Vector3d pos_w = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat_w = Eigen::Quaterniond::Identity();
  Eigen::Vector3d lin_vel_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d ang_vel_b = Eigen::Vector3d::Zero();
};

// Yaw (rad) of a base orientation: heading of its x axis projected on the ground plane.
double YawOf(const Eigen::Quaterniond& quat_w);

// Writes the 15 features of `base` relative to a sequence that started at start_pos_w with
// heading start_yaw into out[0..14].
void ComputeStateFeatures(const BaseKinematics& base, const Eigen::Vector3d& start_pos_w,
                          double start_yaw, float* out);

}  // namespace hmloco
