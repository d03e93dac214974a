# Stage 12 of the terrain walker: left-right symmetry augmentation (rsl_rl's symmetry config;
# docs/training.md) on the stage 11 walker. Every PPO minibatch gets its mirrored copy, so the
# walker learns from each stairs descent and its mirror image. Everything else is stage 8's
# control recipe (the shares, rewards and curriculum that trained the stage 11 walker); the
# equal-step control is configs/train/terrain_stage12_control.yaml (same start, seed, steps):
#   hmloco train --config configs/train/terrain_stage12_symmetry.yaml --init-from assets/policies/terrain_walk_stage11.h5
defaults: [terrain_stage8.yaml]

symmetry:
  data_augmentation: true

ppo:
  max_iterations: 2000

runner:
  name: terrain_stage12_symmetry
  seed: 12
  save_interval: 500
  max_wall_clock_s: 0
