# Stage 3 of the terrain walker: continues assets/policies/terrain_walk_stage2.h5 (stage 2,
# configs/train/terrain_stage2.yaml) on the type that moved least; its result is kept as
# terrain_walk_stage3.h5. After stage 2 the curriculum
# had stairs up at level 1.5 of 10 (5-8 cm risers) while boxes reached 5.5 and stairs down 3.2:
#   hmloco train --config configs/train/terrain_stage3.yaml --init-from assets/policies/terrain_walk_stage2.h5
# One change against stage 2 (so that, unlike stage 2, what it does is attributable to it):
#   - stairs up gets 4 of every 12 envs (twice its stage-2 share); stairs down and boxes keep 2,
#     flat, the slopes and rough keep 1 each so that they are not forgotten.
defaults: [terrain_stage2.yaml]

terrain:
  type_shares: [1, 1, 1, 1, 4, 2, 2]   # flat, slope_up, slope_down, rough, stairs_up, stairs_down, boxes

runner:
  name: terrain_stage3
  seed: 3
  max_wall_clock_s: 5400
