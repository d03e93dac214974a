# Heightmap policy on the mixed-terrain curriculum (flat, slopes, rough, stairs up/down, boxes):
# the flat walker's recipe (flat.yaml: rewards, gait clock, networks, PPO) plus the default
# 165-point ground-truth heightmap, warm-started from the shipped walker so that it starts out
# walking (its heightmap columns start at zero):
#   hmloco train --config configs/train/terrain.yaml --init-from assets/policies/flat_walk.h5
# docs/benchmarks.md has the run that produced assets/policies/terrain_walk_stage1.h5 (stage 1 of
# the shipped terrain_walk.h5; stages 2-6 are configs/train/terrain_stage{2,3,4,5,6}.yaml, stage 7
# configs/train/terrain_stage7_stumble10.yaml).
defaults: [flat.yaml]

terrain:
  mode: curriculum
  curriculum: true
  max_init_level: 2

heightmap:
  enabled: true
  source: ground_truth

# Heading commands (Isaac Lab's rough G1): wz steers towards a sampled heading, so robots walk
# straight for most of an episode and the curriculum's distance rule can promote them (with a
# free wz of up to 1 rad/s a robot circles on a ~1 m radius and is never promoted).
commands:
  heading_mode: true
  heading_stiffness: 0.5

# Climbing needs vertical base velocity: no penalty on it (Isaac Lab's rough G1 sets 0 too).
# The flat gait shuffles: a swing height over the terrain under the foot (Unitree rl_gym's
# feet_swing_height, here relative to the terrain) asks for feet that clear step edges.
rewards:
  lin_vel_z_l2: 0.0
  feet_swing_height: {weight: -20.0, target: 0.10}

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
      - {name: heightmap}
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
      - {name: heightmap_gt}

# A warm start begins with a small step: at 1e-3 the first Adam steps (each parameter moved by
# ~lr) gave a mean KL of 3.5 in the first iteration and knocked the walker over.
ppo:
  learning_rate: 1.0e-4
  max_iterations: 3000

runner:
  name: terrain
  save_interval: 100
  seed: 1
