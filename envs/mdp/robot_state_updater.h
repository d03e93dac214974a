// Fills a RobotState from mjData after a control step: base kinematics, joints, feet contact
// timers and illegal contacts. Every id is resolved at construction; Update does no lookups.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "envs/env_config.h"
#include "envs/pd_controller.h"
#include "envs/robot_state.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {

class RobotStateUpdater {
 public:
  // Throws ConfigError naming the robot.* / terminations.* field of an unknown body or site.
  RobotStateUpdater(const mjModel* model, const RobotConfig& robot,
                    const TerminationConfig& terminations, const PdController& pd,
                    double soft_limit_factor = 0.9);

  int base_body() const { return base_body_; }
  int root_qpos_adr() const { return root_qpos_adr_; }
  int root_dof_adr() const { return root_dof_adr_; }
  int terrain_geom() const { return terrain_geom_; }

  // Zeroes the timers and actions and sizes the vectors; call once per env at allocation.
  void Allocate(RobotState* state) const;
  // After a reset: kinematics from d, timers and actions cleared.
  void Reset(const mjData* d, const TerrainMap& terrain, RobotState* state) const;
  // After a control step of length dt.
  void Update(const mjData* d, const TerrainMap& terrain, double dt, RobotState* state) const;

 private:
  void UpdateKinematics(const mjData* d, const TerrainMap& terrain, RobotState* state) const;

  const mjModel* model_;
  const PdController& pd_;
  int base_body_ = -1, root_qpos_adr_ = 0, root_dof_adr_ = 0, terrain_geom_ = -1;
  int foot_body_[2] = {-1, -1};
  std::vector<int> sole_geoms_[2];  // per foot: its geoms that collide (FootState::sole_points_w)
  // Per geom: 0 none, 1 left foot, 2 right foot, 3 illegal-contact body.  (ngeom)
  std::vector<unsigned char> geom_role_;
  Eigen::VectorXd lower_, upper_;  // (num_joints) soft joint limits
  double contact_force_threshold_ = 1.0;  // N
};

}  // namespace hmloco
