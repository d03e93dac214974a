// What one env knows about its robot after a control step: the quantities reward, observation
// and termination terms read. Refreshed once per control step by RobotStateUpdater; terms never
// touch mjData directly, so every term can be unit-tested on a hand-built RobotState.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace hmloco {

struct FootState {
  bool in_contact = false;
  bool first_contact = false;    // touched down during this control step
  bool first_air = false;        // lifted off during this control step
  double air_time = 0.0;         // current swing duration (s), 0 while in contact
  double contact_time = 0.0;     // current stance duration (s), 0 while in the air
  double last_air_time = 0.0;    // duration of the last completed swing (s)
  double last_contact_time = 0.0;  // duration of the last completed stance (s)
  double contact_force = 0.0;    // normal force from the terrain (N)
  // Total force of the terrain on the foot (normal + friction), world frame (N): its horizontal
  // part is large when the foot pushes against a riser instead of standing on a tread.
  Eigen::Vector3d contact_force_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_w = Eigen::Vector3d::Zero();  // foot body position, world frame
  double height = 0.0;  // foot body origin above the terrain directly under it (m)
  Eigen::Vector3d vel_w = Eigen::Vector3d::Zero();  // foot body linear velocity, world frame
  // World positions of the foot's collision geoms (the G1's four sole spheres), (3, geoms): where
  // the sole meets the ground, for terms that look at the terrain under the whole foot.
  Eigen::Matrix3Xd sole_points_w;
};

struct VelocityCommand {
  double vx = 0.0, vy = 0.0, wz = 0.0;  // base frame, m/s and rad/s
  double heading = 0.0;                 // heading target (heading mode only)
  bool standing = false;
};

struct RobotState {
  // Base (pelvis).
  Eigen::Vector3d base_pos_w = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_quat_w = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_lin_vel_b = Eigen::Vector3d::Zero();  // base frame
  Eigen::Vector3d base_ang_vel_b = Eigen::Vector3d::Zero();  // base frame
  Eigen::Vector3d projected_gravity_b = Eigen::Vector3d(0, 0, -1);  // unit gravity, base frame
  double base_height = 0.0;   // pelvis height above the terrain directly under it (m)
  double base_yaw = 0.0;

  // Joints, in action order: (num_joints)
  Eigen::VectorXd joint_pos;      // rad
  Eigen::VectorXd joint_pos_rel;  // joint_pos - default
  Eigen::VectorXd joint_vel;      // rad/s
  Eigen::VectorXd joint_acc;      // finite difference of joint_vel over the control step
  Eigen::VectorXd torque;         // applied in the last substep (N m)
  Eigen::VectorXd joint_lower, joint_upper;  // soft limits (shared, copied at allocation)

  // Actions: (num_joints)
  Eigen::VectorXd action;       // this step's action
  Eigen::VectorXd last_action;  // previous step's action

  std::array<FootState, 2> feet;  // 0 = left, 1 = right
  VelocityCommand command;

  bool illegal_contact = false;  // a configured body touches the terrain
  bool terminated = false;       // this step ended the episode by a termination (not a time-out)
  double step_dt = 0.02;         // control period (s)
  int episode_step = 0;
  // Gait clock in [0, 1): episode time / commands.gait_period_s, mod 1. The left foot's phase;
  // the right foot's is half a period later.
  double gait_phase = 0.0;

  void Allocate(int num_joints) {
    for (Eigen::VectorXd* v : {&joint_pos, &joint_pos_rel, &joint_vel, &joint_acc, &torque,
                               &joint_lower, &joint_upper, &action, &last_action}) {
      v->setZero(num_joints);
    }
  }
};

}  // namespace hmloco
