# Stage 5 of the terrain walker: continues assets/policies/terrain_walk_stage4.h5 (stage 4,
# configs/train/terrain_stage4.yaml), whose 100-episode suite left 15 cm stairs up at 46 % falls
# and its curriculum level at 3.5 of 10 (every other type 5.3-6.1):
#   hmloco train --config configs/train/terrain_stage5.yaml --init-from assets/policies/terrain_walk_stage4.h5
# One change against stage 4, the lever stages 3 and 4 measured (a type's share of envs):
#   - stairs up gets 8 of every 18 envs (44 %, from 4 of 14, 29 %); stairs down keeps 4 (22 %),
#     boxes 2, flat, the slopes and rough 1 each.
defaults: [terrain_stage4.yaml]

terrain:
  type_shares: [1, 1, 1, 1, 8, 4, 2]   # flat, slope_up, slope_down, rough, stairs_up, stairs_down, boxes

runner:
  name: terrain_stage5
  seed: 5
  max_wall_clock_s: 5700
