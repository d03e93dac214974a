#include "perception/dataset/scripted_walk.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace hmloco {
namespace {

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

void UpdatePoses(const mjModel* m, mjData* d) {
  mj_kinematics(m, d);
  mj_comPos(m, d);  // subtree centres of mass: tracking cameras need them
  mj_camlight(m, d);
}

ScriptedWalk::ScriptedWalk(const mjModel* m, const RobotConfig& robot,
                           const ScriptedWalkConfig& config, const TerrainMap& terrain,
                           double step_dt)
    : m_(m), config_(config), terrain_(terrain), dt_(step_dt) {
  DatasetConfig check;
  check.walk = config;
  ValidateDatasetConfig(check);
  const int body = mj_name2id(m, mjOBJ_BODY, robot.base_body.c_str());
  if (body < 0) throw ConfigError("robot.base_body", "no body named '" + robot.base_body + "'");
  const int jnt = m->body_jntadr[body];
  if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE) {
    throw ConfigError("robot.base_body", "'" + robot.base_body + "' has no free joint");
  }
  free_qpos_ = m->jnt_qposadr[jnt];
  free_dof_ = m->jnt_dofadr[jnt];
  for (const JointConfig& j : robot.joints) {
    GaitJoint g = Resolve(j.name);
    if (g.qpos_adr < 0) throw ConfigError("robot.joints", "no joint named '" + j.name + "'");
    g.default_pos = j.default_pos;
    joints_.push_back(g);
  }
  const char* sides[2] = {"left_", "right_"};
  const char* names[4] = {"hip_pitch", "knee", "ankle_pitch", "shoulder_pitch"};
  for (int s = 0; s < 2; ++s) {
    for (int k = 0; k < 4; ++k) {
      const std::string name = std::string(sides[s]) + names[k];
      gait_[s][k] = Resolve(name);
      for (const JointConfig& j : robot.joints) {
        if (j.name == name) gait_[s][k].default_pos = j.default_pos;
      }
    }
  }
  qpos_prev_.setZero(m->nq);
}

ScriptedWalk::GaitJoint ScriptedWalk::Resolve(const std::string& name) const {
  GaitJoint g;
  const int j = mj_name2id(m_, mjOBJ_JOINT, name.c_str());
  if (j < 0 || m_->jnt_type[j] == mjJNT_FREE || m_->jnt_type[j] == mjJNT_BALL) return g;
  g.qpos_adr = m_->jnt_qposadr[j];
  if (m_->jnt_limited[j]) {
    g.lo = m_->jnt_range[2 * j];
    g.hi = m_->jnt_range[2 * j + 1];
  }
  return g;
}

double ScriptedWalk::RawGround(double x, double y) const {
  const double r = config_.ground_radius;
  return (terrain_.Height(x, y) + terrain_.Height(x + r, y) + terrain_.Height(x - r, y) +
          terrain_.Height(x, y + r) + terrain_.Height(x, y - r)) /
         5.0;
}

void ScriptedWalk::DrawTarget(Rng& rng) {
  const ScriptedWalkConfig& c = config_;
  target_ = Eigen::Vector3d(rng.Uniform(c.vx_min, c.vx_max), rng.Uniform(-c.vy_max, c.vy_max),
                            rng.Uniform(-c.wz_max, c.wz_max));
  resample_left_ = rng.Uniform(c.resample_min_s, c.resample_max_s);
}

void ScriptedWalk::Reset(const Eigen::Vector2d& xy, double yaw,
                         const Eigen::Vector2d& region_center, double region_half, Rng& rng,
                         mjData* d) {
  xy_ = xy;
  yaw_ = yaw;
  center_ = region_center;
  half_ = region_half;
  phase_ = rng.Uniform();
  DrawTarget(rng);
  // Drawn only when asked for, so a walk without jitter keeps its random stream.
  const ScriptedWalkConfig& c = config_;
  height_offset_ = c.height_jitter > 0 ? rng.Uniform(-c.height_jitter, c.height_jitter) : 0.0;
  pitch_offset_ = c.pitch_jitter > 0 ? rng.Uniform(-c.pitch_jitter, c.pitch_jitter) : 0.0;
  command_ = target_;
  ground_ = RawGround(xy.x(), xy.y());
  for (int i = 0; i < m_->nq; ++i) d->qpos[i] = m_->qpos0[i];
  WritePose(d);
  // The first frame's velocities are the command's (no previous pose to difference).
  const Eigen::Matrix3d r = base_.quat_w.toRotationMatrix();
  const Eigen::Vector3d v_w(std::cos(yaw) * command_.x() - std::sin(yaw) * command_.y(),
                            std::sin(yaw) * command_.x() + std::cos(yaw) * command_.y(), 0.0);
  base_.lin_vel_b = r.transpose() * v_w;
  base_.ang_vel_b = r.transpose() * Eigen::Vector3d(0, 0, command_.z());
  for (int i = 0; i < m_->nv; ++i) d->qvel[i] = 0.0;
  for (int i = 0; i < m_->nq; ++i) qpos_prev_[i] = d->qpos[i];
}

void ScriptedWalk::Step(Rng& rng, mjData* d) {
  const ScriptedWalkConfig& c = config_;
  resample_left_ -= dt_;
  if (resample_left_ <= 0.0) DrawTarget(rng);
  // Turn back towards the region's centre before its edge (at least 1 rad/s, so a walk with
  // wz_max = 0 still stays on its tile).
  const Eigen::Vector2d rel = xy_ - center_;
  if (std::max(std::abs(rel.x()), std::abs(rel.y())) > half_ - c.tile_margin) {
    const double to_center = std::atan2(-rel.y(), -rel.x());
    const double wz = std::max(c.wz_max, 1.0);
    target_.z() = std::clamp(2.0 * WrapAngle(to_center - yaw_), -wz, wz);
    target_.y() = 0.0;
  }
  const double alpha = c.command_tau > 0 ? 1.0 - std::exp(-dt_ / c.command_tau) : 1.0;
  command_ += alpha * (target_ - command_);

  const Eigen::Vector3d pos_prev = base_.pos_w;
  const Eigen::Quaterniond quat_prev = base_.quat_w;
  // Midpoint heading for the translation.
  const double yaw_mid = yaw_ + 0.5 * dt_ * command_.z();
  xy_ += dt_ * Eigen::Vector2d(std::cos(yaw_mid) * command_.x() - std::sin(yaw_mid) * command_.y(),
                               std::sin(yaw_mid) * command_.x() + std::cos(yaw_mid) * command_.y());
  yaw_ = WrapAngle(yaw_ + dt_ * command_.z());
  const double beta = c.ground_tau > 0 ? 1.0 - std::exp(-dt_ / c.ground_tau) : 1.0;
  ground_ += beta * (RawGround(xy_.x(), xy_.y()) - ground_);
  const double speed = std::hypot(command_.x(), command_.y());
  phase_ += dt_ * c.gait_frequency * std::min(1.0, speed / 0.3);
  phase_ -= std::floor(phase_);
  WritePose(d);

  // Velocities: finite differences of the path over this step.
  const Eigen::Matrix3d r = base_.quat_w.toRotationMatrix();
  base_.lin_vel_b = r.transpose() * (base_.pos_w - pos_prev) / dt_;
  const Eigen::AngleAxisd delta(quat_prev.conjugate() * base_.quat_w);
  base_.ang_vel_b = delta.axis() * (delta.angle() / dt_);
  if (delta.angle() == 0.0) base_.ang_vel_b.setZero();
  const Eigen::Vector3d v_w = r * base_.lin_vel_b;
  for (int i = 0; i < 3; ++i) {
    d->qvel[free_dof_ + i] = v_w[i];  // free joint: linear world, angular body frame
    d->qvel[free_dof_ + 3 + i] = base_.ang_vel_b[i];
  }
  for (int j = 0; j < m_->njnt; ++j) {
    if (m_->jnt_type[j] != mjJNT_HINGE && m_->jnt_type[j] != mjJNT_SLIDE) continue;
    const int q = m_->jnt_qposadr[j];
    d->qvel[m_->jnt_dofadr[j]] = (d->qpos[q] - qpos_prev_[q]) / dt_;
  }
  for (int i = 0; i < m_->nq; ++i) qpos_prev_[i] = d->qpos[i];
}

void ScriptedWalk::WritePose(mjData* d) {
  const ScriptedWalkConfig& c = config_;
  const double speed = std::hypot(command_.x(), command_.y());
  const double s = std::min(1.0, speed / 0.5);  // gait amplitude grows with speed
  const double th = 2.0 * M_PI * phase_;
  const double z = ground_ + c.height + height_offset_ + s * c.bob_amplitude * std::cos(2.0 * th);
  const double roll = s * c.roll_amplitude * std::sin(th);
  const double pitch = s * c.pitch_amplitude * std::sin(2.0 * th) +
                       c.lean_per_speed * command_.x() + pitch_offset_;
  base_.pos_w = Eigen::Vector3d(xy_.x(), xy_.y(), z);
  base_.quat_w = Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  base_.quat_w.normalize();
  double* q = d->qpos + free_qpos_;
  q[0] = base_.pos_w.x();
  q[1] = base_.pos_w.y();
  q[2] = base_.pos_w.z();
  q[3] = base_.quat_w.w();
  q[4] = base_.quat_w.x();
  q[5] = base_.quat_w.y();
  q[6] = base_.quat_w.z();
  for (const GaitJoint& j : joints_) d->qpos[j.qpos_adr] = std::clamp(j.default_pos, j.lo, j.hi);
  for (int side = 0; side < 2; ++side) {
    const double ph = th + side * M_PI;  // the legs half a stride apart
    const double swing = std::max(0.0, std::cos(ph));  // this leg swings forward
    const double knee = s * c.knee_amplitude * swing;
    const double values[4] = {
        -s * c.hip_amplitude * std::sin(ph),  // hip pitch (negative: thigh forward)
        knee,                                 // knee bends in swing
        -0.5 * knee,                          // ankle keeps the foot level
        s * c.arm_amplitude * std::sin(ph),   // arm swings against its leg
    };
    for (int k = 0; k < 4; ++k) {
      const GaitJoint& g = gait_[side][k];
      if (g.qpos_adr < 0) continue;
      d->qpos[g.qpos_adr] = std::clamp(g.default_pos + values[k], g.lo, g.hi);
    }
  }
}

}  // namespace hmloco
