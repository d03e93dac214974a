# Stage 4 of the terrain walker: continues assets/policies/terrain_walk_stage3.h5 (stage 3,
# configs/train/terrain_stage3.yaml), whose 100-episode suite left 15 cm stairs down at 52 % falls
# and its curriculum level at 3.7 of 10 (stairs up 2.6, every other type 5.6-6.8); its result
# is kept as terrain_walk_stage4.h5 (docs/benchmarks.md, "Stage 4"):
#   hmloco train --config configs/train/terrain_stage4.yaml --init-from assets/policies/terrain_walk_stage3.h5
# One change against stage 3, the lever stage 3 measured on stairs up (at equal steps, 15 cm
# stairs-up falls 79 % with twice the share vs 98 % without, docs/benchmarks.md):
#   - stairs down gets 4 of every 14 envs (twice its stage-3 share); stairs up keeps 4, boxes 2,
#     flat, the slopes and rough 1 each.
defaults: [terrain_stage3.yaml]

terrain:
  type_shares: [1, 1, 1, 1, 4, 4, 2]   # flat, slope_up, slope_down, rough, stairs_up, stairs_down, boxes

runner:
  name: terrain_stage4
  seed: 4
  max_wall_clock_s: 6000
