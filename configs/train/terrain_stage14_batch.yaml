# Stage 14 of the terrain walker: four times the batch at the same env steps. Stage 11 showed the
# walker on a plateau from 6M to 37M env steps, and stage 12's control updates it with 6144
# samples per iteration (256 envs x 24 steps, minibatches of 1536), a sixteenth of Isaac Lab's
# 4096 envs: each of its 20 Adam steps per iteration follows a noisy gradient. Here 1024 envs
# (minibatches of 6144) for a quarter of the iterations, so the env steps (12.29M) and
# snapshots (6.1M, 12.3M) are the control's; everything else, start and seed included, is stage
# 12's equal-step control (configs/train/terrain_stage12_control.yaml):
#   hmloco train --config configs/train/terrain_stage14_batch.yaml --init-from assets/policies/terrain_walk_stage11.h5
defaults: [terrain_stage12_control.yaml]

env:
  num_envs: 1024

ppo:
  max_iterations: 500

runner:
  name: terrain_stage14_batch
  save_interval: 250
