// Joint-space PD control computed in C++ every physics substep:
//   torque = clip(kp * (target - q) - kd * qdot, -limit, limit)
// with target = default_pos + action_scale * action. Ids are resolved once at construction.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "envs/env_config.h"

namespace hmloco {

class PdController {
 public:
  // Resolves every configured joint and its same-named motor actuator; the torque limit is the
  // actuator's ctrlrange. Throws ConfigError("robot.joints[i].name", ...) for unknown names.
  PdController(const mjModel* model, const RobotConfig& robot);

  int num_joints() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& joint_names() const { return names_; }
  const Eigen::VectorXd& default_pos() const { return default_pos_; }  // (num_joints)
  const Eigen::VectorXd& kp() const { return kp_; }
  const Eigen::VectorXd& kd() const { return kd_; }
  const Eigen::VectorXd& torque_limit() const { return torque_limit_; }
  const std::vector<int>& qpos_adr() const { return qpos_adr_; }
  const std::vector<int>& dof_adr() const { return dof_adr_; }
  const std::vector<int>& actuator_id() const { return actuator_id_; }
  double action_scale() const { return action_scale_; }

  // targets = default + action_scale * action, (num_joints).
  void Targets(const float* action, double* targets) const;
  // Writes the clipped PD joint torques for `targets` into d->ctrl (as torque / gear);
  // `torque_out` (num_joints, joint torques) may be null.
  void Apply(const double* targets, mjData* d, double* torque_out) const;
  // Sets the joints of d to the default pose (velocities zero); does not touch the free joint.
  void SetDefaultPose(mjData* d) const;

 private:
  std::vector<std::string> names_;
  std::vector<int> qpos_adr_, dof_adr_, actuator_id_;
  Eigen::VectorXd default_pos_, kp_, kd_, torque_limit_;  // (num_joints)
  Eigen::VectorXd inv_gear_;  // (num_joints) 1 / actuator gear: ctrl = torque / gear
  double action_scale_ = 0.25;
};

}  // namespace hmloco
