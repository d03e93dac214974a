# Stage 7 of the terrain walker: stage 6 (assets/policies/terrain_walk_stage6.h5) continued with the same
# shares and rewards, the control of an equal-step pair with configs/train/terrain_stage7_stumble.yaml:
#   hmloco train --config configs/train/terrain_stage7.yaml --init-from assets/policies/terrain_walk_stage6.h5
# Two changes against stage 6, both in the stumble arm too:
#   - start levels drawn from 0..5 instead of 0..2: the warm-started policy already walks level 5
#     on every type but stairs up, so the first ~400 iterations no longer climb back (a robot
#     that cannot walk its start level is demoted after its first episode);
#   - feet_stumble at a weight too small to shape anything (1e-6 of the stumble arm's), so
#     metrics.csv logs how often the control's feet push against risers: reward/feet_stumble
#     / -1e-6 = stumbling foot-seconds per episode.
defaults: [terrain_stage6.yaml]

terrain:
  max_init_level: 5

rewards:
  feet_stumble: {weight: -1.0e-6, ratio: 2.0}

ppo:
  max_iterations: 2000

runner:
  name: terrain_stage7
  seed: 8
  max_wall_clock_s: 0
