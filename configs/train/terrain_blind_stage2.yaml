# Stage 2 of the blind baseline: configs/train/terrain_stage2.yaml (2x envs on stairs and boxes,
# analytic foot contacts, the same budget) without the heightmap in the actor, continuing the
# blind stage 1 (configs/train/terrain_blind.yaml) as the heightmap walker's stage 2 continues
# its stage 1:
#   hmloco train --config configs/train/terrain_blind_stage2.yaml --init-from runs/<blind stage 1>/checkpoint.h5
defaults: [terrain_stage2.yaml]

observations:
  policy:
    terms:
      - {name: base_lin_vel, noise: 0.1}
      - {name: base_ang_vel, scale: 0.25, noise: 0.2}
      - {name: projected_gravity, noise: 0.05}
      - {name: velocity_commands}
      - {name: gait_phase}
      - {name: joint_pos_rel, noise: 0.01}
      - {name: joint_vel, scale: 0.05, noise: 1.5}
      - {name: last_action}

runner:
  name: terrain-blind-stage2
