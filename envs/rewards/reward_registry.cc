// The one explicit name -> factory map of every reward term.
#include "envs/rewards/reward_term.h"
#include "envs/rewards/reward_term_factories.h"

namespace hmloco {

const std::map<std::string, RewardFactory>& RewardRegistry() {
  static const std::map<std::string, RewardFactory> registry = {
      {"track_lin_vel_xy_exp", MakeTrackLinVelXyExp},
      {"track_ang_vel_z_exp", MakeTrackAngVelZExp},
      {"lin_vel_z_l2", MakeLinVelZL2},
      {"ang_vel_xy_l2", MakeAngVelXyL2},
      {"flat_orientation_l2", MakeFlatOrientationL2},
      {"base_height_l2", MakeBaseHeightL2},
      {"termination", MakeTermination},
      {"undesired_contacts", MakeUndesiredContacts},
      {"dof_torques_l2", MakeDofTorquesL2},
      {"dof_acc_l2", MakeDofAccL2},
      {"action_rate_l2", MakeActionRateL2},
      {"dof_pos_limits", MakeDofPosLimits},
      {"joint_deviation", MakeJointDeviation},
      {"stand_still", MakeStandStill},
      {"feet_air_time", MakeFeetAirTime},
      {"feet_air_time_symmetry", MakeFeetAirTimeSymmetry},
      {"feet_slide", MakeFeetSlide},
      {"feet_stumble", MakeFeetStumble},
      {"feet_edge", MakeFeetEdge},
      {"feet_swing_height", MakeFeetSwingHeight},
      {"feet_gait", MakeFeetGait},
  };
  return registry;
}

}  // namespace hmloco
