// Base (pelvis) terms: velocity tracking, unwanted base motion, orientation, height, and the
// episode-ending events.
#include <cmath>

#include "envs/rewards/lambda_term.h"
#include "envs/rewards/reward_term_factories.h"
#include "envs/rewards/term_params.h"

namespace hmloco {
namespace {

// Base linear velocity in the yaw-aligned (heading) frame: the commanded velocity's frame
// stays level on slopes, as in Isaac Lab's track_lin_vel_xy_yaw_frame_exp.
Eigen::Vector2d YawFrameLinVel(const RobotState& s) {
  const Eigen::Matrix3d r = s.base_quat_w.toRotationMatrix();
  const Eigen::Vector3d v_w = r * s.base_lin_vel_b;
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  const double c = std::cos(yaw), sn = std::sin(yaw);
  return {c * v_w.x() + sn * v_w.y(), -sn * v_w.x() + c * v_w.y()};
}

}  // namespace

// exp(-|cmd_xy - v_xy|^2 / std^2), v in the base frame (or the yaw frame with yaw_frame: 1).
std::unique_ptr<RewardTerm> MakeTrackLinVelXyExp(const RewardTermConfig& c, const RewardSetup&) {
  TermParams p(c);
  const double std_dev = p.PositiveNumber("std", 0.5);
  const bool yaw_frame = p.Flag("yaw_frame", false);
  p.CheckNoUnknown();
  const double inv_var = 1.0 / (std_dev * std_dev);
  return MakeLambdaTerm([inv_var, yaw_frame](const RobotState& s) {
    const Eigen::Vector2d v =
        yaw_frame ? YawFrameLinVel(s) : Eigen::Vector2d(s.base_lin_vel_b.head<2>());
    const double ex = s.command.vx - v.x(), ey = s.command.vy - v.y();
    return std::exp(-(ex * ex + ey * ey) * inv_var);
  });
}

// exp(-(cmd_wz - w_z)^2 / std^2), w in the base frame (or the world frame with world_frame: 1).
std::unique_ptr<RewardTerm> MakeTrackAngVelZExp(const RewardTermConfig& c, const RewardSetup&) {
  TermParams p(c);
  const double std_dev = p.PositiveNumber("std", 0.5);
  const bool world_frame = p.Flag("world_frame", false);
  p.CheckNoUnknown();
  const double inv_var = 1.0 / (std_dev * std_dev);
  return MakeLambdaTerm([inv_var, world_frame](const RobotState& s) {
    const double wz = world_frame ? (s.base_quat_w * s.base_ang_vel_b).z() : s.base_ang_vel_b.z();
    const double e = s.command.wz - wz;
    return std::exp(-e * e * inv_var);
  });
}

// v_z^2 (base frame).
std::unique_ptr<RewardTerm> MakeLinVelZL2(const RewardTermConfig& c, const RewardSetup&) {
  TermParams(c).CheckNoUnknown();
  return MakeLambdaTerm(
      [](const RobotState& s) { return s.base_lin_vel_b.z() * s.base_lin_vel_b.z(); });
}

// w_x^2 + w_y^2 (base frame).
std::unique_ptr<RewardTerm> MakeAngVelXyL2(const RewardTermConfig& c, const RewardSetup&) {
  TermParams(c).CheckNoUnknown();
  return MakeLambdaTerm(
      [](const RobotState& s) { return s.base_ang_vel_b.head<2>().squaredNorm(); });
}

// g_x^2 + g_y^2 of the projected gravity: zero when the base is level.
std::unique_ptr<RewardTerm> MakeFlatOrientationL2(const RewardTermConfig& c, const RewardSetup&) {
  TermParams(c).CheckNoUnknown();
  return MakeLambdaTerm(
      [](const RobotState& s) { return s.projected_gravity_b.head<2>().squaredNorm(); });
}

// (base_height - target)^2, base_height measured above the terrain under the base.
std::unique_ptr<RewardTerm> MakeBaseHeightL2(const RewardTermConfig& c, const RewardSetup&) {
  TermParams p(c);
  const double target = p.PositiveNumber("target", 0.78);
  p.CheckNoUnknown();
  return MakeLambdaTerm([target](const RobotState& s) {
    const double e = s.base_height - target;
    return e * e;
  });
}

// 1 on the step that ends the episode by a termination (time-outs excluded).
std::unique_ptr<RewardTerm> MakeTermination(const RewardTermConfig& c, const RewardSetup&) {
  TermParams(c).CheckNoUnknown();
  return MakeLambdaTerm([](const RobotState& s) { return s.terminated ? 1.0 : 0.0; });
}

// 1 while a configured illegal-contact body touches the terrain.
std::unique_ptr<RewardTerm> MakeUndesiredContacts(const RewardTermConfig& c, const RewardSetup&) {
  TermParams(c).CheckNoUnknown();
  return MakeLambdaTerm([](const RobotState& s) { return s.illegal_contact ? 1.0 : 0.0; });
}

}  // namespace hmloco
