# Stage 8 of the terrain walker: the shipped stage-7 walker (assets/policies/terrain_walk_stage7_stumble10.h5,
# the stumble arm at -10) continued with the same shares and rewards for 2000 iterations, the
# control of an equal-step pair with configs/train/terrain_stage8_edge.yaml:
#   hmloco train --config configs/train/terrain_stage8.yaml --init-from assets/policies/terrain_walk_stage7_stumble10.h5
# feet_edge is logged at a weight too small to shape anything, so metrics.csv shows how often the
# control's stance feet straddle a riser or box edge: reward/feet_edge / -1e-6 = foot-seconds per
# episode.
defaults: [terrain_stage7_stumble10.yaml]

rewards:
  feet_edge: {weight: -1.0e-6, drop: 0.07}

runner:
  name: terrain_stage8
  seed: 9
