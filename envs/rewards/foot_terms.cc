// Gait terms over the two feet (0 = left, 1 = right).
#include <algorithm>
#include <cmath>

#include "envs/rewards/lambda_term.h"
#include "envs/rewards/reward_term_factories.h"
#include "envs/rewards/standing_command.h"
#include "envs/rewards/term_params.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {

// Isaac Lab's feet_air_time_positive_biped: in single stance (exactly one foot down), the
// shorter of the stance foot's contact time and the swing foot's air time, clipped at
// `threshold`; 0 in double support, in flight and for standing commands. Rewards long,
// alternating steps, but on its own also standing on one leg (see feet_air_time_symmetry).
std::unique_ptr<RewardTerm> MakeFeetAirTime(const RewardTermConfig& c, const RewardSetup&) {
  TermParams p(c);
  const double threshold = p.PositiveNumber("threshold", 0.4);
  const double command_threshold = p.NonNegativeNumber("command_threshold", 0.1);
  p.CheckNoUnknown();
  return MakeLambdaTerm([threshold, command_threshold](const RobotState& s) {
    const FootState& l = s.feet[0];
    const FootState& r = s.feet[1];
    if (l.in_contact == r.in_contact || IsStandingCommand(s.command, command_threshold)) {
      return 0.0;
    }
    const double l_mode = l.in_contact ? l.contact_time : l.air_time;
    const double r_mode = r.in_contact ? r.contact_time : r.air_time;
    return std::min(std::min(l_mode, r_mode), threshold);
  });
}

// The paper's symmetry penalty magnitude: (air_L - air_R)^2 + (stance_L - stance_R)^2 over the
// last completed swing and stance durations, each difference clipped to +-clip. With
// include_current (default), a phase still running counts once it outlasts the last completed
// one: otherwise a foot held up forever never completes a swing and the exploit it is meant to
// close (stand on one leg, collect the air-time reward) goes unpenalized.
std::unique_ptr<RewardTerm> MakeFeetAirTimeSymmetry(const RewardTermConfig& c, const RewardSetup&) {
  TermParams p(c);
  const double clip = p.PositiveNumber("clip", 0.5);
  const bool include_current = p.Flag("include_current", true);
  p.CheckNoUnknown();
  return MakeLambdaTerm([clip, include_current](const RobotState& s) {
    auto air = [include_current](const FootState& f) {
      return include_current ? std::max(f.last_air_time, f.air_time) : f.last_air_time;
    };
    auto stance = [include_current](const FootState& f) {
      return include_current ? std::max(f.last_contact_time, f.contact_time) : f.last_contact_time;
    };
    const double d_air = std::clamp(air(s.feet[0]) - air(s.feet[1]), -clip, clip);
    const double d_stance = std::clamp(stance(s.feet[0]) - stance(s.feet[1]), -clip, clip);
    return d_air * d_air + d_stance * d_stance;
  });
}

// sum over feet in contact of the foot's horizontal world speed (m/s).
std::unique_ptr<RewardTerm> MakeFeetSlide(const RewardTermConfig& c, const RewardSetup&) {
  TermParams(c).CheckNoUnknown();
  return MakeLambdaTerm([](const RobotState& s) {
    double sum = 0.0;
    for (const FootState& f : s.feet) {
      if (f.in_contact) sum += f.vel_w.head<2>().norm();
    }
    return sum;
  });
}

// legged_gym's stumble, per foot: number of feet (0..2) pushed more sideways than up by the
// terrain, |F_xy| > ratio * |F_z| (total terrain force on the foot, world frame). On a tread the
// horizontal part is friction, at most ~mu * F_z (mu = 1 on the G1's floor); a foot against a
// riser is pushed by a near-vertical face (a 5 cm heightfield cell makes a 15 cm riser a 72 deg
// face: |F_xy| ~ 3 |F_z| without friction), so the default ratio 2 separates the two where
// legged_gym's 5 assumes vertical mesh faces.
std::unique_ptr<RewardTerm> MakeFeetStumble(const RewardTermConfig& c, const RewardSetup&) {
  TermParams p(c);
  const double ratio = p.PositiveNumber("ratio", 2.0);
  p.CheckNoUnknown();
  return MakeLambdaTerm([ratio](const RobotState& s) {
    double feet = 0.0;
    for (const FootState& f : s.feet) {
      const Eigen::Vector3d& force = f.contact_force_w;
      if (force.head<2>().norm() > ratio * std::abs(force.z())) feet += 1.0;
    }
    return feet;
  });
}

// Feet standing on an edge (extreme-parkour's feet_edge, over the heightfield): number of feet
// (0..2) in contact whose sole points (FootState::sole_points_w) stand over terrain heights that
// differ by more than `drop` m: the sole straddles a riser or a box edge, part of it over the
// lower level, where a small slip rolls the foot off (stepping down) or the toe stands against
// the riser (stepping up). The default 7 cm is above what a 0.4 slope or 8 cm rough ground puts
// under the G1's sole and below a 15 cm riser or box edge: of 20000 random placements of its four
// sole spheres (any yaw), none on those two, 40 % on 15 cm stairs and 12 % on 15 cm boxes do
// (tests/envs/reward_terms_test.cc checks the three with 2000 placements each).
std::unique_ptr<RewardTerm> MakeFeetEdge(const RewardTermConfig& c, const RewardSetup& setup) {
  TermParams p(c);
  const double drop = p.PositiveNumber("drop", 0.07);
  p.CheckNoUnknown();
  if (setup.terrain == nullptr) throw ConfigError("rewards." + c.name, "needs the env's terrain");
  const TerrainMap* terrain = setup.terrain;
  return MakeLambdaTerm([drop, terrain](const RobotState& s) {
    double feet = 0.0;
    for (const FootState& f : s.feet) {
      if (!f.in_contact) continue;
      double low = 1e9, high = -1e9;
      for (Eigen::Index k = 0; k < f.sole_points_w.cols(); ++k) {
        const double h = terrain->Height(f.sole_points_w(0, k), f.sole_points_w(1, k));
        low = std::min(low, h);
        high = std::max(high, h);
      }
      if (high - low > drop) feet += 1.0;
    }
    return feet;
  });
}

// Unitree rl_gym's feet_swing_height, over the terrain: sum over feet in the air of
// (height - target)^2, 0 for standing commands. height = the foot body's origin above the terrain
// directly under it (lookahead 0), or above the highest terrain from there to `lookahead` m ahead
// along the foot's horizontal velocity (sampled every lookahead / 4). Why: the G1's toe reaches
// 12 cm ahead of the foot origin, so measured against the floor directly under the origin a swing
// towards a 15 cm riser is asked to stay below the riser's edge until the origin has passed it
// (the toe meets the riser); measured against what lies ahead it is asked to clear the edge as it
// comes near. Ahead only: a foot stepping down is not held up by the step it leaves behind.
std::unique_ptr<RewardTerm> MakeFeetSwingHeight(const RewardTermConfig& c, const RewardSetup& s) {
  TermParams p(c);
  const double target = p.PositiveNumber("target", 0.12);
  const double command_threshold = p.NonNegativeNumber("command_threshold", 0.1);
  const double lookahead = p.NonNegativeNumber("lookahead", 0.0);
  p.CheckNoUnknown();
  if (lookahead > 0.0 && s.terrain == nullptr) {
    throw ConfigError("rewards." + c.name + ".lookahead", "needs the env's terrain");
  }
  const TerrainMap* terrain = lookahead > 0.0 ? s.terrain : nullptr;
  constexpr double kMinSpeed = 0.05;  // m/s: below it the foot has no direction to look along
  return MakeLambdaTerm([target, command_threshold, terrain, lookahead](const RobotState& s) {
    if (IsStandingCommand(s.command, command_threshold)) return 0.0;
    double sum = 0.0;
    for (const FootState& f : s.feet) {
      if (f.in_contact) continue;
      double height = f.height;
      const Eigen::Vector2d vel = f.vel_w.head<2>();
      const double speed = vel.norm();
      if (terrain != nullptr && speed > kMinSpeed) {
        const Eigen::Vector2d step = (lookahead / 4.0 / speed) * vel;
        double ground = f.pos_w.z() - f.height;  // the terrain under the foot
        for (int k = 1; k <= 4; ++k) {
          const Eigen::Vector2d q = f.pos_w.head<2>() + k * step;
          ground = std::max(ground, terrain->Height(q.x(), q.y()));
        }
        height = f.pos_w.z() - ground;
      }
      sum += (height - target) * (height - target);
    }
    return sum;
  });
}

// Number of feet (0..2) whose contact matches the gait clock: the left foot should be in stance
// while gait_phase < stance_share, the right foot half a period later (unitree rl_gym's
// "contact" reward). For standing commands both feet should be down.
std::unique_ptr<RewardTerm> MakeFeetGait(const RewardTermConfig& c, const RewardSetup&) {
  TermParams p(c);
  const double stance_share = p.PositiveNumber("stance_share", 0.55);
  const double command_threshold = p.NonNegativeNumber("command_threshold", 0.1);
  p.CheckNoUnknown();
  if (stance_share >= 1.0) {
    throw ConfigError("rewards." + c.name + ".stance_share",
                      "must be in (0, 1), got " + std::to_string(stance_share));
  }
  return MakeLambdaTerm([stance_share, command_threshold](const RobotState& s) {
    const bool standing = IsStandingCommand(s.command, command_threshold);
    double matches = 0.0;
    for (int foot = 0; foot < 2; ++foot) {
      const double phase = std::fmod(s.gait_phase + 0.5 * foot, 1.0);
      const bool stance = standing || phase < stance_share;
      matches += s.feet[foot].in_contact == stance ? 1.0 : 0.0;
    }
    return matches;
  });
}

}  // namespace hmloco
