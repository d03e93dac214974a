// Each reward term on hand-built robot states with analytic answers, including gait sequences
// that show the air-time exploit (standing on one leg) and how the symmetry term closes it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "envs/rewards/reward_term.h"
#include "envs/robot_state.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {
namespace {

constexpr int kNumJoints = 23;

std::vector<std::string> G1JointNames() {
  std::vector<std::string> names;
  for (const char* side : {"left", "right"}) {
    for (const char* j :
         {"hip_pitch", "hip_roll", "hip_yaw", "knee", "ankle_pitch", "ankle_roll"}) {
      names.push_back(std::string(side) + "_" + j + "_joint");
    }
  }
  names.push_back("waist_yaw_joint");
  for (const char* side : {"left", "right"}) {
    for (const char* j :
         {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow", "wrist_roll"}) {
      names.push_back(std::string(side) + "_" + j + "_joint");
    }
  }
  return names;
}

RewardSetup G1Setup() {
  RewardSetup setup;
  setup.joint_names = G1JointNames();
  setup.default_pos = Eigen::VectorXd::Zero(kNumJoints);
  setup.torque_limit = Eigen::VectorXd::Constant(kNumJoints, 88.0);
  return setup;
}

// One 4 m tile of 15 cm stairs up (a 1 m platform in its centre), for the terms that read the
// terrain.
TerrainConfig StairsUpTile15cm() {
  TerrainConfig tc;
  tc.types = {"stairs_up"};
  tc.num_levels = 1;
  tc.tile_size = 4.0;
  tc.border = 0.5;
  tc.platform = 1.0;
  tc.step_min = tc.step_max = 0.15;
  return tc;
}

RobotState MakeState() {
  RobotState s;
  s.Allocate(kNumJoints);
  return s;
}

std::unique_ptr<RewardTerm> Build(const std::string& name,
                                  std::map<std::string, double> params = {},
                                  std::map<std::string, std::string> string_params = {}) {
  RewardTermConfig config;
  config.name = name;
  config.weight = 1.0;
  config.params = std::move(params);
  config.string_params = std::move(string_params);
  return RewardRegistry().at(name)(config, G1Setup());
}

// The ConfigError path thrown while building `name` with the given parameters ("" if none).
std::string BuildErrorPath(const std::string& name, std::map<std::string, double> params,
                           std::map<std::string, std::string> string_params = {}) {
  try {
    Build(name, std::move(params), std::move(string_params));
  } catch (const ConfigError& e) {
    return e.path();
  }
  return "";
}

int JointIndex(const std::string& name) {
  const auto names = G1JointNames();
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

// ---- base terms ----

TEST(RewardTerms, TrackLinVelXyExpInBaseFrame) {
  auto term = Build("track_lin_vel_xy_exp");
  RobotState s = MakeState();
  s.command.vx = 1.0;
  s.command.vy = 0.5;
  s.base_lin_vel_b = {1.0, 0.5, 0.3};  // z is not tracked
  EXPECT_DOUBLE_EQ(term->Compute(s), 1.0);
  s.base_lin_vel_b = {0.5, 0.5, 0.0};  // error 0.5 -> exp(-0.25 / 0.25)
  EXPECT_NEAR(term->Compute(s), std::exp(-1.0), 1e-12);
  auto narrow = Build("track_lin_vel_xy_exp", {{"std", 0.25}});
  EXPECT_NEAR(narrow->Compute(s), std::exp(-4.0), 1e-12);
}

TEST(RewardTerms, TrackLinVelXyExpInYawFrameIgnoresPitch) {
  auto yaw_term = Build("track_lin_vel_xy_exp", {{"yaw_frame", 1.0}});
  auto base_term = Build("track_lin_vel_xy_exp");
  RobotState s = MakeState();
  const double yaw = 0.7, pitch = 0.4;
  s.base_quat_w = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY());
  // Moving at 0.8 m/s along the heading, level, while the base is pitched.
  const Eigen::Vector3d v_w =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(0.8, 0.0, 0.0);
  s.base_lin_vel_b = s.base_quat_w.conjugate() * v_w;
  s.command.vx = 0.8;
  EXPECT_NEAR(yaw_term->Compute(s), 1.0, 1e-12);
  // In the pitched base frame the forward speed reads 0.8 cos(pitch) plus a vertical part.
  const double ex = 0.8 - 0.8 * std::cos(pitch);
  EXPECT_NEAR(base_term->Compute(s), std::exp(-ex * ex / 0.25), 1e-12);
}

TEST(RewardTerms, TrackAngVelZExp) {
  auto term = Build("track_ang_vel_z_exp");
  RobotState s = MakeState();
  s.command.wz = 1.0;
  s.base_ang_vel_b = {0.3, -0.2, 0.5};
  EXPECT_NEAR(term->Compute(s), std::exp(-1.0), 1e-12);
  // World frame: a base rolled by 90 deg turning about its own y axis turns about world z.
  auto world = Build("track_ang_vel_z_exp", {{"world_frame", 1.0}});
  s.base_quat_w = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  s.base_ang_vel_b = {0.0, 1.0, 0.0};
  EXPECT_NEAR(world->Compute(s), 1.0, 1e-12);
  EXPECT_NEAR(term->Compute(s), std::exp(-4.0), 1e-12);
}

TEST(RewardTerms, BaseMotionOrientationAndHeight) {
  RobotState s = MakeState();
  s.base_lin_vel_b = {2.0, 1.0, 0.3};
  s.base_ang_vel_b = {0.1, 0.2, 5.0};
  EXPECT_NEAR(Build("lin_vel_z_l2")->Compute(s), 0.09, 1e-12);
  EXPECT_NEAR(Build("ang_vel_xy_l2")->Compute(s), 0.05, 1e-12);

  EXPECT_DOUBLE_EQ(Build("flat_orientation_l2")->Compute(s), 0.0);  // level base
  const double roll = 0.3;
  s.projected_gravity_b =
      Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).inverse() * Eigen::Vector3d(0, 0, -1);
  EXPECT_NEAR(Build("flat_orientation_l2")->Compute(s), std::sin(roll) * std::sin(roll), 1e-12);

  s.base_height = 0.70;
  EXPECT_NEAR(Build("base_height_l2")->Compute(s), 0.08 * 0.08, 1e-12);
  EXPECT_NEAR(Build("base_height_l2", {{"target", 0.75}})->Compute(s), 0.05 * 0.05, 1e-12);
}

TEST(RewardTerms, TerminationAndUndesiredContacts) {
  RobotState s = MakeState();
  EXPECT_EQ(Build("termination")->Compute(s), 0.0);
  EXPECT_EQ(Build("undesired_contacts")->Compute(s), 0.0);
  s.terminated = true;
  s.illegal_contact = true;
  EXPECT_EQ(Build("termination")->Compute(s), 1.0);
  EXPECT_EQ(Build("undesired_contacts")->Compute(s), 1.0);
}

// ---- joint terms ----

TEST(RewardTerms, TorquesAndAccelerationsOverAllOrSelectedJoints) {
  RobotState s = MakeState();
  const int l_knee = JointIndex("left_knee_joint"), r_knee = JointIndex("right_knee_joint");
  s.torque[0] = 2.0;
  s.torque[l_knee] = -3.0;
  s.torque[r_knee] = 1.0;
  s.torque[22] = 4.0;  // right wrist
  EXPECT_DOUBLE_EQ(Build("dof_torques_l2")->Compute(s), 4 + 9 + 1 + 16);
  EXPECT_DOUBLE_EQ(Build("dof_torques_l2", {}, {{"joints", "knee"}})->Compute(s), 10.0);
  // Globs match the whole name: "*_hip_*" picks the six hip joints, left_hip_pitch among them.
  EXPECT_DOUBLE_EQ(Build("dof_torques_l2", {}, {{"joints", "*_hip_*, *_knee_joint"}})->Compute(s),
                   4 + 9 + 1);
  s.joint_acc = s.torque * 10.0;
  EXPECT_DOUBLE_EQ(Build("dof_acc_l2")->Compute(s), 3000.0);
  EXPECT_DOUBLE_EQ(Build("dof_acc_l2", {}, {{"joints", "wrist"}})->Compute(s), 1600.0);
}

TEST(RewardTerms, ActionRate) {
  RobotState s = MakeState();
  s.action[0] = 1.0;
  s.last_action[0] = 0.5;
  s.action[5] = -0.2;
  s.last_action[5] = 0.1;
  EXPECT_NEAR(Build("action_rate_l2")->Compute(s), 0.25 + 0.09, 1e-12);
}

TEST(RewardTerms, DofPosLimitsSumsTheOvershoot) {
  RobotState s = MakeState();
  s.joint_lower.setConstant(-1.0);
  s.joint_upper.setConstant(1.0);
  const int l_ankle = JointIndex("left_ankle_pitch_joint");
  s.joint_pos[0] = 1.5;         // 0.5 above
  s.joint_pos[1] = -1.2;        // 0.2 below
  s.joint_pos[2] = 0.99;        // inside
  s.joint_pos[l_ankle] = -1.1;  // 0.1 below
  EXPECT_NEAR(Build("dof_pos_limits")->Compute(s), 0.8, 1e-12);
  EXPECT_NEAR(Build("dof_pos_limits", {}, {{"joints", "ankle"}})->Compute(s), 0.1, 1e-12);
  s.joint_pos.setZero();
  EXPECT_EQ(Build("dof_pos_limits")->Compute(s), 0.0);
}

TEST(RewardTerms, JointDeviationDefaultsToHipYawRollArmsAndWaist) {
  RobotState s = MakeState();
  s.joint_pos_rel.setConstant(-0.1);
  // 2 hip_yaw + 2 hip_roll + 6 shoulder + 2 elbow + 2 wrist + 1 waist = 15 joints.
  EXPECT_NEAR(Build("joint_deviation")->Compute(s), 1.5, 1e-12);
  s.joint_pos_rel.setZero();
  s.joint_pos_rel[JointIndex("left_knee_joint")] = 1.0;  // a locomotion joint: not penalized
  EXPECT_EQ(Build("joint_deviation")->Compute(s), 0.0);
  EXPECT_DOUBLE_EQ(Build("joint_deviation", {}, {{"joints", "knee"}})->Compute(s), 1.0);
}

TEST(RewardTerms, JointPatternErrorsNameThePath) {
  EXPECT_EQ(BuildErrorPath("joint_deviation", {}, {{"joints", "hip_yaw,tail"}}),
            "rewards.joint_deviation.joints");
  EXPECT_EQ(BuildErrorPath("joint_deviation", {}, {{"joints", "hip_yaw,,elbow"}}),
            "rewards.joint_deviation.joints");
  EXPECT_EQ(BuildErrorPath("dof_torques_l2", {}, {{"joints", "*knee*"}}), "");
  EXPECT_EQ(BuildErrorPath("dof_torques_l2", {}, {{"joints", "knee*"}}),
            "rewards.dof_torques_l2.joints");  // a glob matches the whole name
  try {
    Build("joint_deviation", {}, {{"joints", "tail"}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'tail'"), std::string::npos) << e.what();
  }
}

TEST(RewardTerms, StandStillOnlyForStandingCommands) {
  auto term = Build("stand_still");
  RobotState s = MakeState();
  s.joint_pos_rel.setConstant(0.1);
  s.command.vx = 0.5;
  EXPECT_EQ(term->Compute(s), 0.0);
  s.command.vx = 0.0;
  s.command.wz = 0.5;  // turning in place is not standing
  EXPECT_EQ(term->Compute(s), 0.0);
  s.command.wz = 0.05;  // below the 0.1 threshold
  EXPECT_NEAR(term->Compute(s), 2.3, 1e-12);
  s.command = VelocityCommand{};
  s.command.vx = 0.8;
  s.command.standing = true;  // the flag wins
  EXPECT_NEAR(term->Compute(s), 2.3, 1e-12);
}

// ---- foot terms ----

RobotState SingleStance(double stance_time, double swing_time) {
  RobotState s = MakeState();
  s.command.vx = 0.5;
  s.feet[0].in_contact = true;
  s.feet[0].contact_time = stance_time;
  s.feet[1].in_contact = false;
  s.feet[1].air_time = swing_time;
  return s;
}

TEST(RewardTerms, FeetAirTimeRewardsSingleStanceUpToTheThreshold) {
  auto term = Build("feet_air_time");
  EXPECT_NEAR(term->Compute(SingleStance(0.3, 0.2)), 0.2, 1e-12);  // min of the two
  EXPECT_NEAR(term->Compute(SingleStance(0.1, 0.3)), 0.1, 1e-12);
  EXPECT_NEAR(term->Compute(SingleStance(0.7, 0.6)), 0.4, 1e-12);  // clipped at 0.4 s
  EXPECT_NEAR(Build("feet_air_time", {{"threshold", 0.3}})->Compute(SingleStance(0.7, 0.6)), 0.3,
              1e-12);

  RobotState mirrored = SingleStance(0.0, 0.0);  // right foot down, left foot up
  std::swap(mirrored.feet[0], mirrored.feet[1]);
  mirrored.feet[1].contact_time = 0.25;
  mirrored.feet[0].air_time = 0.35;
  EXPECT_NEAR(term->Compute(mirrored), 0.25, 1e-12);

  RobotState both_down = SingleStance(0.3, 0.2);
  both_down.feet[1].in_contact = true;
  both_down.feet[1].contact_time = 0.3;
  EXPECT_EQ(term->Compute(both_down), 0.0);
  RobotState flight = SingleStance(0.3, 0.2);
  flight.feet[0].in_contact = false;
  flight.feet[0].air_time = 0.3;
  EXPECT_EQ(term->Compute(flight), 0.0);
}

TEST(RewardTerms, FeetAirTimeIsZeroForStandingCommands) {
  auto term = Build("feet_air_time");
  RobotState s = SingleStance(0.3, 0.2);
  s.command.standing = true;
  EXPECT_EQ(term->Compute(s), 0.0);
  s.command = VelocityCommand{};
  s.command.vx = 0.05;
  s.command.vy = 0.05;  // |v| 0.07 < 0.1
  EXPECT_EQ(term->Compute(s), 0.0);
  s.command.wz = 0.6;  // turning in place needs steps
  EXPECT_NEAR(term->Compute(s), 0.2, 1e-12);
}

// Advances one foot by one control step the way the state updater does: on touch-down the
// swing that just ended becomes last_air_time, on lift-off the stance becomes last_contact_time.
void StepFoot(FootState& f, bool contact, double dt) {
  f.first_contact = contact && !f.in_contact;
  f.first_air = !contact && f.in_contact;
  if (f.first_contact) {
    f.last_air_time = f.air_time;
    f.air_time = 0.0;
  }
  if (f.first_air) {
    f.last_contact_time = f.contact_time;
    f.contact_time = 0.0;
  }
  (contact ? f.contact_time : f.air_time) += dt;
  f.in_contact = contact;
}

constexpr double kDt = 0.02;

// Contact pattern of one gait cycle, in steps: left swing, double support, right swing, double
// support.
struct Gait {
  int left_swing, double_support, right_swing;
  int cycle() const { return left_swing + right_swing + 2 * double_support; }
  bool LeftDown(int step) const { return step % cycle() >= left_swing; }
  bool RightDown(int step) const {
    const int t = step % cycle();
    return t < left_swing + double_support || t >= left_swing + double_support + right_swing;
  }
};

struct GaitReturn {
  double air_time = 0.0;  // sum of feet_air_time * dt
  double symmetry = 0.0;  // sum of feet_air_time_symmetry * dt
  double max_symmetry = 0.0;
};

// Walks `warmup` steps of `gait`, then `steps` more of `gait` or, with one_leg, of the left foot
// planted and the right foot held up; sums the two terms over the second part.
GaitReturn RunGait(const Gait& gait, int warmup, int steps, bool one_leg,
                   const RewardTerm& air_time, const RewardTerm& symmetry) {
  RobotState s = MakeState();
  s.command.vx = 0.6;
  s.feet[0].in_contact = s.feet[1].in_contact = true;
  GaitReturn out;
  for (int k = 0; k < warmup + steps; ++k) {
    const bool measure = k >= warmup;
    StepFoot(s.feet[0], measure && one_leg ? true : gait.LeftDown(k), kDt);
    StepFoot(s.feet[1], measure && one_leg ? false : gait.RightDown(k), kDt);
    if (!measure) continue;
    const double sym = symmetry.Compute(s);
    out.air_time += air_time.Compute(s) * kDt;
    out.symmetry += sym * kDt;
    out.max_symmetry = std::max(out.max_symmetry, sym);
  }
  return out;
}

TEST(RewardTerms, SymmetryIsZeroForASymmetricGait) {
  auto air_time = Build("feet_air_time");
  auto symmetry = Build("feet_air_time_symmetry");
  const Gait walk{20, 5, 20};  // 0.4 s swings, 0.6 s stances
  const GaitReturn r =
      RunGait(walk, 5 * walk.cycle(), 5 * walk.cycle(), false, *air_time, *symmetry);
  EXPECT_EQ(r.max_symmetry, 0.0);
  // Single stance 0.8 s of each 1 s cycle with the swing time ramping 0.02 -> 0.4 s: two
  // swings of sum_k 0.02 k * dt (k = 1..20) = 0.084 each per second.
  EXPECT_NEAR(r.air_time / 5.0, 0.168, 1e-9);
}

TEST(RewardTerms, SymmetryPenalizesALimpWithTheClippedSquaredDifferences) {
  auto air_time = Build("feet_air_time");
  auto symmetry = Build("feet_air_time_symmetry");
  const Gait limp{10, 5, 25};  // left swings 0.2 s, right 0.5 s
  const int warmup = 5 * limp.cycle();
  RobotState s = MakeState();
  s.feet[0].in_contact = s.feet[1].in_contact = true;
  for (int k = 0; k < warmup; ++k) {
    StepFoot(s.feet[0], limp.LeftDown(k), kDt);
    StepFoot(s.feet[1], limp.RightDown(k), kDt);
  }
  // Swings 0.2 vs 0.5 s; stances (double support + the other foot's swing + double support)
  // 0.7 vs 0.4 s: both differences are 0.3 s.
  EXPECT_NEAR(symmetry->Compute(s), 2 * 0.3 * 0.3, 1e-9);
  const GaitReturn r = RunGait(limp, warmup, 5 * limp.cycle(), false, *air_time, *symmetry);
  EXPECT_NEAR(r.max_symmetry, 0.18, 1e-9);

  const Gait hop{5, 5, 45};  // 0.1 s vs 0.9 s swings: differences clipped to 0.5 s
  const GaitReturn h = RunGait(hop, 5 * hop.cycle(), hop.cycle(), false, *air_time, *symmetry);
  EXPECT_NEAR(h.max_symmetry, 0.5, 1e-9);
  auto wide = Build("feet_air_time_symmetry", {{"clip", 1.0}});
  const GaitReturn w = RunGait(hop, 5 * hop.cycle(), hop.cycle(), false, *air_time, *wide);
  EXPECT_NEAR(w.max_symmetry, 2 * 0.8 * 0.8, 1e-9);
}

TEST(RewardTerms, StandingOnOneLegBeatsWalkingOnAirTimeAloneButNotWithSymmetry) {
  auto air_time = Build("feet_air_time");
  auto symmetry = Build("feet_air_time_symmetry");
  const Gait walk{20, 5, 20};
  // Switch to one leg just before the right foot's natural lift-off, so every completed phase
  // of the warm-up is a full, symmetric one.
  const int warmup = 5 * walk.cycle() + walk.left_swing + walk.double_support;
  const int steps = 5 * walk.cycle();  // 5 s
  const GaitReturn walking = RunGait(walk, warmup, steps, false, *air_time, *symmetry);
  const GaitReturn one_leg = RunGait(walk, warmup, steps, true, *air_time, *symmetry);

  // The exploit: holding the right foot up earns the clipped 0.4 almost all the time.
  EXPECT_GT(one_leg.air_time, 2.0 * walking.air_time);
  // The symmetry penalty sees the ever-growing swing and stance: both differences saturate at
  // the 0.5 s clip, giving 0.25 + 0.25.
  EXPECT_NEAR(one_leg.max_symmetry, 0.5, 1e-9);
  // With the flat-terrain weights (air time 0.75, symmetry -1.0) walking now pays more.
  const double w_air = 0.75, w_sym = -1.0;
  EXPECT_GT(w_air * walking.air_time + w_sym * walking.symmetry,
            w_air * one_leg.air_time + w_sym * one_leg.symmetry + 1.0);

  // On the last completed durations alone the held-up foot never completes its swing, so the
  // symmetric history of the warm-up hides the exploit: that is why include_current defaults to 1.
  auto completed_only = Build("feet_air_time_symmetry", {{"include_current", 0.0}});
  const GaitReturn hidden = RunGait(walk, warmup, steps, true, *air_time, *completed_only);
  EXPECT_EQ(hidden.max_symmetry, 0.0);
}

TEST(RewardTerms, FeetSlideCountsOnlyFeetInContact) {
  auto term = Build("feet_slide");
  RobotState s = MakeState();
  s.feet[0].in_contact = s.feet[1].in_contact = true;  // both planted
  EXPECT_EQ(term->Compute(s), 0.0);
  s.feet[0].vel_w = {0.3, 0.4, 0.5};  // sliding left foot: horizontal speed 0.5 (z ignored)
  EXPECT_NEAR(term->Compute(s), 0.5, 1e-12);
  s.feet[1].in_contact = false;  // a fast swing foot is not sliding
  s.feet[1].vel_w = {2.0, 0.0, 0.0};
  EXPECT_NEAR(term->Compute(s), 0.5, 1e-12);
  s.feet[1].in_contact = true;
  EXPECT_NEAR(term->Compute(s), 2.5, 1e-12);
}

TEST(RewardTerms, FeetStumbleCountsFeetPushedMoreSidewaysThanUp) {
  auto term = Build("feet_stumble");  // ratio 2
  RobotState s = MakeState();
  EXPECT_EQ(term->Compute(s), 0.0);  // no contact, no force
  s.feet[0].contact_force_w = {60.0, 80.0, 300.0};  // on a tread: friction 100 N under 300 N
  s.feet[1].contact_force_w = {0.0, 0.0, 250.0};
  EXPECT_EQ(term->Compute(s), 0.0);
  s.feet[1].contact_force_w = {-150.0, 0.0, 50.0};  // against a riser: 150 N sideways, 50 N up
  EXPECT_EQ(term->Compute(s), 1.0);
  s.feet[0].contact_force_w = {0.0, 90.0, -40.0};  // |F_z| counts: a foot pressed down too
  EXPECT_EQ(term->Compute(s), 2.0);
  auto lenient = Build("feet_stumble", {{"ratio", 5.0}});  // legged_gym's
  EXPECT_EQ(lenient->Compute(s), 0.0);
  EXPECT_EQ(BuildErrorPath("feet_stumble", {{"ratio", 0.0}}), "rewards.feet_stumble.ratio");
}

TEST(RewardTerms, FeetEdgeCountsFeetInContactWhoseSoleStraddlesAStep) {
  // A sole 14 cm long (the G1's heel to toe spheres) along x.
  const TerrainMap map(StairsUpTile15cm());
  const Eigen::Vector2d centre = map.TileCenter(0, 0);
  double riser_x = 0.0;  // the first x right of the centre where the ground rises 14 cm in 6 cm
  for (double x = centre.x(); x < centre.x() + 1.8 && riser_x == 0.0; x += 0.01) {
    if (map.Height(x + 0.06, centre.y()) - map.Height(x, centre.y()) > 0.14) riser_x = x;
  }
  ASSERT_NE(riser_x, 0.0) << "no 15 cm riser found";
  auto sole = [&](double heel_x) {  // heel_l, heel_r, toe_l, toe_r at sphere height
    Eigen::Matrix3Xd points(3, 4);
    const double y = centre.y();
    for (int k = 0; k < 4; ++k) {
      const double x = heel_x + (k >= 2 ? 0.14 : 0.0);
      points.col(k) = Eigen::Vector3d(x, y + (k % 2 == 0 ? 0.025 : -0.025),
                                      map.Height(x, y) + 0.015);
    }
    return points;
  };

  RewardSetup setup = G1Setup();
  setup.terrain = &map;
  RewardTermConfig config;
  config.name = "feet_edge";
  config.weight = 1.0;
  const auto term = RewardRegistry().at("feet_edge")(config, setup);
  RobotState s = MakeState();
  s.feet[0].in_contact = s.feet[1].in_contact = true;
  s.feet[0].sole_points_w = sole(riser_x - 0.30);  // whole sole on the lower tread
  s.feet[1].sole_points_w = sole(riser_x + 0.08);  // whole sole on the upper tread
  EXPECT_EQ(term->Compute(s), 0.0);
  s.feet[1].sole_points_w = sole(riser_x - 0.07);  // heel below, toe above the riser
  EXPECT_EQ(term->Compute(s), 1.0);
  s.feet[0].sole_points_w = sole(riser_x - 0.10);
  EXPECT_EQ(term->Compute(s), 2.0);
  s.feet[0].in_contact = false;  // a foot in the air stands on nothing
  EXPECT_EQ(term->Compute(s), 1.0);
  config.params = {{"drop", 0.2}};  // higher than the riser: no edge
  EXPECT_EQ(RewardRegistry().at("feet_edge")(config, setup)->Compute(s), 0.0);

  EXPECT_EQ(BuildErrorPath("feet_edge", {}), "rewards.feet_edge");  // needs the terrain
  config.params = {{"drop", 0.0}};
  try {
    RewardRegistry().at("feet_edge")(config, setup);
    ADD_FAILURE() << "drop 0 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "rewards.feet_edge.drop");
  }
}

// The default 7 cm drop against the terrains it must tell apart: the G1's four sole spheres
// (heel -3.5 cm, toe +10.5 cm, +-2.5 cm sideways) at random places and yaws in one 8 m tile.
TEST(RewardTerms, FeetEdgeDefaultDropSeparatesStepsFromRoughGroundAndSlopes) {
  auto straddling_share = [](const TerrainConfig& tc) {
    const TerrainMap map(tc);
    RewardSetup setup = G1Setup();
    setup.terrain = &map;
    RewardTermConfig config;
    config.name = "feet_edge";
    config.weight = 1.0;
    const auto term = RewardRegistry().at("feet_edge")(config, setup);
    const Eigen::Vector2d centre = map.TileCenter(0, 0);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> offset(-3.5, 3.5), yaw(0.0, 2.0 * M_PI);
    RobotState s = MakeState();
    s.feet[0].in_contact = true;
    s.feet[0].sole_points_w.resize(3, 4);
    constexpr int kPlacements = 2000;
    int edges = 0;
    for (int n = 0; n < kPlacements; ++n) {
      const double x = centre.x() + offset(rng), y = centre.y() + offset(rng), a = yaw(rng);
      int k = 0;
      for (const double fx : {-0.035, 0.105}) {
        for (const double fy : {-0.025, 0.025}) {
          const double px = x + fx * std::cos(a) - fy * std::sin(a);
          const double py = y + fx * std::sin(a) + fy * std::cos(a);
          s.feet[0].sole_points_w.col(k++) = Eigen::Vector3d(px, py, map.Height(px, py));
        }
      }
      edges += static_cast<int>(term->Compute(s));
    }
    return static_cast<double>(edges) / kPlacements;
  };
  auto tile = [](const char* type) {
    TerrainConfig tc;
    tc.types = {type};
    tc.num_levels = 1;
    tc.curriculum = false;
    tc.rough_min = tc.rough_max = 0.08;
    tc.slope_rise_min = tc.slope_rise_max = 0.4;
    tc.step_min = tc.step_max = 0.15;
    tc.box_min = tc.box_max = 0.15;
    return tc;
  };
  EXPECT_EQ(straddling_share(tile("rough")), 0.0);
  EXPECT_EQ(straddling_share(tile("slope_up")), 0.0);
  EXPECT_NEAR(straddling_share(tile("stairs_up")), 0.40, 0.05);
  EXPECT_NEAR(straddling_share(tile("boxes")), 0.12, 0.04);
}

TEST(RewardTerms, FeetSwingHeightPenalizesSwingFeetAwayFromTheTargetAboveTheTerrain) {
  auto term = Build("feet_swing_height", {{"target", 0.1}});
  RobotState s = MakeState();
  s.command.vx = 0.5;
  s.feet[0].in_contact = s.feet[1].in_contact = true;
  s.feet[0].height = s.feet[1].height = 0.04;  // planted feet are not swinging
  EXPECT_EQ(term->Compute(s), 0.0);
  s.feet[1].in_contact = false;
  s.feet[1].height = 0.07;  // 3 cm short
  EXPECT_NEAR(term->Compute(s), 0.03 * 0.03, 1e-12);
  s.feet[1].height = 0.15;  // 5 cm too high
  EXPECT_NEAR(term->Compute(s), 0.05 * 0.05, 1e-12);
  s.feet[0].in_contact = false;  // both up: both count
  EXPECT_NEAR(term->Compute(s), 0.05 * 0.05 + 0.06 * 0.06, 1e-12);
  s.command.vx = 0.0;  // standing: no gait asked for
  EXPECT_EQ(term->Compute(s), 0.0);
}

TEST(RewardTerms, FeetSwingHeightWithLookaheadMeasuresFromTheHighestTerrainAhead) {
  // Find a riser along +x or -x through the tile centre.
  const TerrainMap map(StairsUpTile15cm());
  const Eigen::Vector2d centre = map.TileCenter(0, 0);
  double edge_x = 0.0, dir = 0.0, low = 0.0, high = 0.0;
  for (double dx = 0.0; dx < 1.8 && dir == 0.0; dx += 0.01) {
    for (const double d : {1.0, -1.0}) {
      const double x = centre.x() + d * dx, y = centre.y();
      // The heightfield ramps a riser over one 5 cm cell: x is on the lower tread, within a
      // cell of the riser's foot, and x + 6 cm on the upper tread.
      const double a = map.Height(x, y), b = map.Height(x + 0.06 * d, y);
      if (b - a > 0.14) {
        edge_x = x, dir = d, low = a, high = b;
        break;
      }
    }
  }
  ASSERT_NE(dir, 0.0) << "no 15 cm riser found";

  RewardSetup setup = G1Setup();
  setup.terrain = &map;
  RewardTermConfig config;
  config.name = "feet_swing_height";
  config.weight = 1.0;
  config.params = {{"target", 0.1}, {"lookahead", 0.15}};
  const auto ahead = RewardRegistry().at("feet_swing_height")(config, setup);
  config.params = {{"target", 0.1}};
  const auto under = RewardRegistry().at("feet_swing_height")(config, setup);

  RobotState s = MakeState();
  s.command.vx = 0.5;
  s.feet[0].in_contact = true;
  s.feet[1].in_contact = false;
  // The swing foot 4-9 cm before the riser, 10 cm above the lower tread, moving towards it: on
  // target against the floor under it, 5 cm under the edge it is about to meet against what lies
  // ahead.
  s.feet[1].pos_w = {edge_x - 0.04 * dir, centre.y(), low + 0.10};
  s.feet[1].height = 0.10;
  s.feet[1].vel_w = {dir * 1.0, 0.0, 0.0};
  EXPECT_NEAR(under->Compute(s), 0.0, 1e-12);
  EXPECT_NEAR(ahead->Compute(s), std::pow(low + 0.10 - high - 0.10, 2), 1e-9);
  // 10 cm above the upper tread: on target.
  s.feet[1].pos_w.z() = high + 0.10;
  s.feet[1].height = high + 0.10 - low;
  EXPECT_NEAR(ahead->Compute(s), 0.0, 1e-9);
  // Moving away from the riser (stepping down it): only the terrain under and ahead counts.
  s.feet[1].pos_w.z() = low + 0.10;
  s.feet[1].height = 0.10;
  s.feet[1].vel_w = {-dir * 1.0, 0.0, 0.0};
  EXPECT_NEAR(ahead->Compute(s), 0.0, 1e-9);
  // A foot with no horizontal speed has no ahead: the floor under it.
  s.feet[1].vel_w = {0.0, 0.0, 0.3};
  EXPECT_NEAR(ahead->Compute(s), 0.0, 1e-9);

  // A lookahead needs the terrain, and is a distance.
  EXPECT_EQ(BuildErrorPath("feet_swing_height", {{"lookahead", 0.1}}),
            "rewards.feet_swing_height.lookahead");
  EXPECT_EQ(BuildErrorPath("feet_swing_height", {{"lookahead", -0.1}}),
            "rewards.feet_swing_height.lookahead");
}

TEST(RewardTerms, FeetGaitCountsFeetWhoseContactMatchesTheClock) {
  auto term = Build("feet_gait");  // stance_share 0.55
  RobotState s = MakeState();
  s.command.vx = 1.0;  // walking
  s.gait_phase = 0.2;  // left in stance (0.2 < 0.55), right in swing (0.7 >= 0.55)
  s.feet[0].in_contact = true, s.feet[1].in_contact = false;
  EXPECT_EQ(term->Compute(s), 2.0);
  s.feet[1].in_contact = true;  // right foot down too early
  EXPECT_EQ(term->Compute(s), 1.0);
  s.feet[0].in_contact = false;  // both wrong
  EXPECT_EQ(term->Compute(s), 0.0);
  s.gait_phase = 0.6;  // left swings (0.6), right stands (0.1): the current contacts match
  EXPECT_EQ(term->Compute(s), 2.0);
  s.gait_phase = 0.52;  // left still in stance (0.52), right too (0.02): double support
  s.feet[0].in_contact = true;
  EXPECT_EQ(term->Compute(s), 2.0);
  // A standing command wants both feet down whatever the clock says.
  s.command = VelocityCommand{};
  s.gait_phase = 0.8;
  EXPECT_EQ(term->Compute(s), 2.0);
  s.feet[1].in_contact = false;
  EXPECT_EQ(term->Compute(s), 1.0);
  auto short_stance = Build("feet_gait", {{"stance_share", 0.4}});
  s.command.vx = 1.0;
  s.gait_phase = 0.45;  // left now in swing, right (0.95) in swing: only the right matches
  EXPECT_EQ(short_stance->Compute(s), 1.0);
}

// ---- parameters ----

TEST(RewardTerms, BadParametersNameTheirPath) {
  EXPECT_EQ(BuildErrorPath("track_lin_vel_xy_exp", {{"sigma", 0.5}}),
            "rewards.track_lin_vel_xy_exp.sigma");
  EXPECT_EQ(BuildErrorPath("track_lin_vel_xy_exp", {{"std", 0.0}}),
            "rewards.track_lin_vel_xy_exp.std");
  EXPECT_EQ(BuildErrorPath("track_lin_vel_xy_exp", {}, {{"std", "wide"}}),
            "rewards.track_lin_vel_xy_exp.std");
  EXPECT_EQ(BuildErrorPath("track_lin_vel_xy_exp", {{"yaw_frame", 0.5}}),
            "rewards.track_lin_vel_xy_exp.yaw_frame");
  EXPECT_EQ(BuildErrorPath("feet_air_time", {{"threshold", -0.4}}),
            "rewards.feet_air_time.threshold");
  EXPECT_EQ(BuildErrorPath("feet_air_time", {{"threshold", NAN}}),
            "rewards.feet_air_time.threshold");
  EXPECT_EQ(BuildErrorPath("feet_slide", {{"scale", 2.0}}), "rewards.feet_slide.scale");
  EXPECT_EQ(BuildErrorPath("feet_gait", {{"stance_share", 1.0}}), "rewards.feet_gait.stance_share");
  EXPECT_EQ(BuildErrorPath("termination", {}, {{"joints", "knee"}}), "rewards.termination.joints");
  EXPECT_EQ(BuildErrorPath("joint_deviation", {{"joints", 3.0}}), "rewards.joint_deviation.joints");
  try {
    Build("feet_air_time_symmetry", {{"clip_s", 0.5}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown parameter"), std::string::npos) << what;
    EXPECT_NE(what.find("clip, include_current"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace hmloco
