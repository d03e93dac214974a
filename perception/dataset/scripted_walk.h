// A scripted kinematic walk that drives the robot for the perception dataset when no policy is
// given: each control step the base's free joint is set so the base follows a commanded path
// (smooth random velocity / yaw-rate commands, turned back before the tile's edge) at a fixed
// height above the ground, with gait-like bobbing and roll/pitch sway; legs and arms follow a
// periodic gait pattern. No physics: the caller updates the poses with UpdatePoses.
//
// The base velocities reported are the finite differences of the path over one control step
// (linear: world displacement rotated into the base frame; angular: log of the relative rotation),
// so they are exactly consistent with the motion the sensors see.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "envs/env_config.h"
#include "envs/random.h"
#include "envs/terrain/terrain_map.h"
#include "perception/dataset/dataset_config.h"
#include "perception/dataset/state_features.h"

namespace hmloco {

// Poses of every body, geom, site and camera from d->qpos (what the sensors read).
void UpdatePoses(const mjModel* m, mjData* d);

class ScriptedWalk {
 public:
  // Resolves the base's free joint (ConfigError "robot.base_body" if it has none), the joints of
  // robot.joints (for the default pose) and the gait joints by their G1 names
  // (<left|right>_hip_pitch, _knee, _ankle_pitch, _shoulder_pitch; joints the model lacks are left
  // at their defaults). Validates config. `terrain` must outlive the walk.
  ScriptedWalk(const mjModel* m, const RobotConfig& robot, const ScriptedWalkConfig& config,
               const TerrainMap& terrain, double step_dt);

  // Starts a walk at xy with heading yaw, kept within the square region of half-size
  // region_half around region_center (a tile); draws the first command with rng and writes the
  // pose into d (call UpdatePoses afterwards).
  void Reset(const Eigen::Vector2d& xy, double yaw, const Eigen::Vector2d& region_center,
             double region_half, Rng& rng, mjData* d);
  // One control step along the path; writes qpos and qvel into d.
  void Step(Rng& rng, mjData* d);

  const BaseKinematics& base() const { return base_; }
  const Eigen::Vector3d& command() const { return command_; }  // (vx, vy, wz) base/yaw frame
  double ground() const { return ground_; }                    // smoothed ground height (m)
  double height_offset() const { return height_offset_; }      // this episode's, m
  double pitch_offset() const { return pitch_offset_; }        // this episode's, rad
  double yaw() const { return yaw_; }
  double step_dt() const { return dt_; }

 private:
  struct GaitJoint {
    int qpos_adr = -1;
    double default_pos = 0.0;
    double lo = -1e9, hi = 1e9;
  };
  GaitJoint Resolve(const std::string& name) const;
  void DrawTarget(Rng& rng);
  double RawGround(double x, double y) const;
  void WritePose(mjData* d);

  const mjModel* m_;
  ScriptedWalkConfig config_;
  const TerrainMap& terrain_;
  double dt_;
  int free_qpos_ = 0, free_dof_ = 0;
  std::vector<GaitJoint> joints_;  // (num configured joints) default pose
  // Per side (0 = left, 1 = right): hip pitch, knee, ankle pitch, shoulder pitch.
  std::array<std::array<GaitJoint, 4>, 2> gait_;
  Eigen::VectorXd qpos_prev_;  // (nq) last step's pose, for joint velocities

  // Path state.
  Eigen::Vector2d xy_ = Eigen::Vector2d::Zero();
  double yaw_ = 0.0, ground_ = 0.0, phase_ = 0.0, resample_left_ = 0.0;
  double height_offset_ = 0.0, pitch_offset_ = 0.0;  // this episode's (config jitter)
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
  double half_ = 1e9;
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero(), target_ = Eigen::Vector3d::Zero();
  BaseKinematics base_;
};

}  // namespace hmloco
