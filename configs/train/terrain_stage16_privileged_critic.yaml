# Stage 16 of the terrain walker: a privileged critic (asymmetric actor-critic, as legged_gym's
# privileged observations). The critic also sees which foot touches the terrain and how high each
# foot and the base are above it (feet_contact, feet_height, base_height: 5 values a deployed
# robot cannot measure). Stage 14 found the 256-env updates noise-limited; on stairs the return
# turns on contact events that the joints and heightmap only imply, so a value function told them
# should give advantages with less noise. The new columns of the critic's first layer start at
# zero (--init-from), so at iteration 0 both networks act as the stage 11 walker's. Everything
# else is stage 12's equal-step control (configs/train/terrain_stage12_control.yaml: same start,
# seed, steps and recipe):
#   hmloco train --config configs/train/terrain_stage16_privileged_critic.yaml --init-from assets/policies/terrain_walk_stage11.h5
defaults: [terrain_stage12_control.yaml]

observations:
  critic:
    terms:
      - {name: base_lin_vel}
      - {name: base_ang_vel, scale: 0.25}
      - {name: projected_gravity}
      - {name: velocity_commands}
      - {name: gait_phase}
      - {name: joint_pos_rel}
      - {name: joint_vel, scale: 0.05}
      - {name: last_action}
      - {name: heightmap_gt, scale: 5.0}
      - {name: feet_contact}
      - {name: feet_height, scale: 5.0}
      - {name: base_height}

runner:
  name: terrain_stage16_privileged_critic
