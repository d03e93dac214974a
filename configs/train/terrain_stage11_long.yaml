# Stage 11 of the terrain walker: stage 8's control recipe (the shipped stage-7 walker continued
# with the same shares and rewards) run about four times as long, to test whether the stairs need
# more steps rather than another lever. Snapshots every 1000 iterations give a fall-rate curve
# against env steps, and the 2000-iteration snapshot is a second seed of stage 8's control:
#   hmloco train --config configs/train/terrain_stage11_long.yaml --init-from assets/policies/terrain_walk_stage7_stumble10.h5
defaults: [terrain_stage8.yaml]

ppo:
  max_iterations: 10000

runner:
  name: terrain_stage11_long
  seed: 11
  save_interval: 1000
  max_wall_clock_s: 6900
