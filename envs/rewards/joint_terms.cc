// Joint terms: effort, smoothness, limits and posture. Those with a `joints` parameter read only
// the joints matched by its patterns (see SelectJoints), resolved here once.
#include <algorithm>

#include "envs/rewards/joint_selection.h"
#include "envs/rewards/lambda_term.h"
#include "envs/rewards/reward_term_factories.h"
#include "envs/rewards/standing_command.h"
#include "envs/rewards/term_params.h"

namespace hmloco {
namespace {

// The `joints` parameter; without it (and with no default patterns) every joint.
JointSubset ReadJoints(TermParams& p, const RewardSetup& setup,
                       const std::string& default_patterns = "") {
  const std::string patterns = p.String("joints", default_patterns);
  if (!p.Has("joints") && default_patterns.empty()) return JointSubset();
  return JointSubset(SelectJoints(patterns, setup.joint_names, p.Path("joints")));
}

}  // namespace

// sum tau_i^2 over the selected joints.
std::unique_ptr<RewardTerm> MakeDofTorquesL2(const RewardTermConfig& c, const RewardSetup& setup) {
  TermParams p(c);
  JointSubset joints = ReadJoints(p, setup);
  p.CheckNoUnknown();
  return MakeLambdaTerm(
      [joints = std::move(joints)](const RobotState& s) { return joints.SumSquares(s.torque); });
}

// sum qdd_i^2 over the selected joints.
std::unique_ptr<RewardTerm> MakeDofAccL2(const RewardTermConfig& c, const RewardSetup& setup) {
  TermParams p(c);
  JointSubset joints = ReadJoints(p, setup);
  p.CheckNoUnknown();
  return MakeLambdaTerm(
      [joints = std::move(joints)](const RobotState& s) { return joints.SumSquares(s.joint_acc); });
}

// sum (a_i - a_last_i)^2 over all actions.
std::unique_ptr<RewardTerm> MakeActionRateL2(const RewardTermConfig& c, const RewardSetup&) {
  TermParams(c).CheckNoUnknown();
  return MakeLambdaTerm(
      [](const RobotState& s) { return (s.action - s.last_action).squaredNorm(); });
}

// sum over the selected joints of how far q lies outside [lower, upper] (rad).
std::unique_ptr<RewardTerm> MakeDofPosLimits(const RewardTermConfig& c, const RewardSetup& setup) {
  TermParams p(c);
  JointSubset joints = ReadJoints(p, setup);
  p.CheckNoUnknown();
  return MakeLambdaTerm([joints = std::move(joints)](const RobotState& s) {
    return joints.Sum(s.joint_pos.size(), [&s](Eigen::Index i) {
      const double q = s.joint_pos[i];
      return std::max(0.0, s.joint_lower[i] - q) + std::max(0.0, q - s.joint_upper[i]);
    });
  });
}

// L1 of (q - q_default) over the joints that do not drive locomotion (hips' yaw/roll, arms,
// waist by default).
std::unique_ptr<RewardTerm> MakeJointDeviation(const RewardTermConfig& c,
                                               const RewardSetup& setup) {
  TermParams p(c);
  JointSubset joints = ReadJoints(p, setup, "hip_yaw,hip_roll,shoulder,elbow,wrist,waist");
  p.CheckNoUnknown();
  return MakeLambdaTerm(
      [joints = std::move(joints)](const RobotState& s) { return joints.SumAbs(s.joint_pos_rel); });
}

// While the command is standing: L1 of (q - q_default) over the selected joints; else 0.
std::unique_ptr<RewardTerm> MakeStandStill(const RewardTermConfig& c, const RewardSetup& setup) {
  TermParams p(c);
  JointSubset joints = ReadJoints(p, setup);
  const double threshold = p.NonNegativeNumber("command_threshold", 0.1);
  p.CheckNoUnknown();
  return MakeLambdaTerm([joints = std::move(joints), threshold](const RobotState& s) {
    return IsStandingCommand(s.command, threshold) ? joints.SumAbs(s.joint_pos_rel) : 0.0;
  });
}

}  // namespace hmloco
