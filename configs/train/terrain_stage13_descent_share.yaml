# Stage 13 of the terrain walker: two of stairs up's eight shares move to stairs down, both stair
# types on 6 of every 18 envs (stairs up 44 % -> 33 %, stairs down 22 % -> 33 %). Chosen when the
# stage 11 walker's falls on both stairs tiles were counted as mostly descents; counted by what the
# robot did the second before the fall, its stairs-up falls are climbs (docs/terrain.md), so this
# arm measures what moving envs from climbing to descending 15 cm steps buys on each. Everything
# else, start, seed and steps included, is stage 12's equal-step control
# (configs/train/terrain_stage12_control.yaml):
#   hmloco train --config configs/train/terrain_stage13_descent_share.yaml --init-from assets/policies/terrain_walk_stage11.h5
defaults: [terrain_stage12_control.yaml]

terrain:
  type_shares: [1, 1, 1, 1, 6, 6, 2]   # flat, slope_up, slope_down, rough, stairs_up, stairs_down, boxes

runner:
  name: terrain_stage13_descent_share
