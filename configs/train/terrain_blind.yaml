# The blind baseline of the terrain walker: configs/train/terrain.yaml (same recipe, curriculum,
# budget and warm start) with the heightmap taken out of the actor's observation. The critic
# keeps its ground-truth heightmap (training-time only), so the two policies differ only in what
# the deployed actor sees:
#   hmloco train --config configs/train/terrain_blind.yaml --init-from assets/policies/flat_walk.h5
defaults: [terrain.yaml]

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
  name: terrain-blind
