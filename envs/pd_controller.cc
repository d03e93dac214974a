#include "envs/pd_controller.h"

#include <algorithm>
#include <cmath>

namespace hmloco {

PdController::PdController(const mjModel* model, const RobotConfig& robot)
    : action_scale_(robot.action_scale) {
  const int n = static_cast<int>(robot.joints.size());
  if (n == 0) throw ConfigError("robot.joints", "no joints configured");
  default_pos_.resize(n);
  kp_.resize(n);
  kd_.resize(n);
  torque_limit_.resize(n);
  inv_gear_.resize(n);
  for (int i = 0; i < n; ++i) {
    const JointConfig& j = robot.joints[i];
    const std::string path = "robot.joints[" + std::to_string(i) + "]";
    const int joint_id = mj_name2id(model, mjOBJ_JOINT, j.name.c_str());
    if (joint_id < 0) throw ConfigError(path + ".name", "no joint '" + j.name + "' in the model");
    if (model->jnt_type[joint_id] != mjJNT_HINGE && model->jnt_type[joint_id] != mjJNT_SLIDE) {
      throw ConfigError(path + ".name", "joint '" + j.name + "' is not a hinge or slide joint");
    }
    const int act_id = mj_name2id(model, mjOBJ_ACTUATOR, j.name.c_str());
    if (act_id < 0) {
      throw ConfigError(path + ".name", "no actuator named '" + j.name + "' in the model");
    }
    if (j.kp < 0 || j.kd < 0) throw ConfigError(path + ".kp", "gains must be non-negative");
    names_.push_back(j.name);
    qpos_adr_.push_back(model->jnt_qposadr[joint_id]);
    dof_adr_.push_back(model->jnt_dofadr[joint_id]);
    actuator_id_.push_back(act_id);
    default_pos_[i] = j.default_pos;
    kp_[i] = j.kp;
    kd_[i] = j.kd;
    // The motor exerts gear * ctrl on the joint: the joint-torque limit is gear * ctrlrange.
    const double gear = model->actuator_gear[6 * act_id];
    if (std::abs(gear) < 1e-12) {
      throw ConfigError(path + ".name", "actuator '" + j.name + "' has gear 0");
    }
    inv_gear_[i] = 1.0 / gear;
    const double hi = model->actuator_ctrllimited[act_id] ? model->actuator_ctrlrange[2 * act_id + 1]
                                                          : 1e9;
    torque_limit_[i] = hi * std::abs(gear);
  }
  if (action_scale_ <= 0) throw ConfigError("robot.action_scale", "must be positive");
}

void PdController::Targets(const float* action, double* targets) const {
  for (int i = 0; i < num_joints(); ++i) targets[i] = default_pos_[i] + action_scale_ * action[i];
}

void PdController::Apply(const double* targets, mjData* d, double* torque_out) const {
  for (int i = 0; i < num_joints(); ++i) {
    const double q = d->qpos[qpos_adr_[i]];
    const double qd = d->qvel[dof_adr_[i]];
    const double tau = std::clamp(kp_[i] * (targets[i] - q) - kd_[i] * qd, -torque_limit_[i],
                                  torque_limit_[i]);
    d->ctrl[actuator_id_[i]] = tau * inv_gear_[i];
    if (torque_out) torque_out[i] = tau;
  }
}

void PdController::SetDefaultPose(mjData* d) const {
  for (int i = 0; i < num_joints(); ++i) {
    d->qpos[qpos_adr_[i]] = default_pos_[i];
    d->qvel[dof_adr_[i]] = 0.0;
  }
}

}  // namespace hmloco
