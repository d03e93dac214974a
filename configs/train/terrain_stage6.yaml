# Stage 6 of the terrain walker, kept as assets/policies/terrain_walk_stage6.h5 (shipped as
# terrain_walk.h5 until stage 7): stage 5
# (configs/train/terrain_stage5.yaml, kept as terrain_walk_stage5.h5) continued for 1600
# iterations with the same shares and rewards, from its export:
#   hmloco train --config configs/train/terrain_stage6.yaml --init-from assets/policies/terrain_walk_stage5.h5
# It is the equal-step control of configs/train/terrain_stage6_lookahead.yaml (the same run with
# the swing-height reward measured against the terrain ahead of the foot; docs/benchmarks.md,
# "Stage 6"), which did not fall less.
defaults: [terrain_stage5.yaml]

ppo:
  max_iterations: 1600

runner:
  name: terrain_stage6
  seed: 7
  max_wall_clock_s: 3600
