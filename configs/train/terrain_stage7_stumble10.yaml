# The stumble arm of stage 7 at ten times the weight, shipped as assets/policies/terrain_walk.h5 until stage 11 (now terrain_walk_stage7_stumble10.h5): configs/train/terrain_stage7_stumble.yaml at
# weight -1 cost under 1 % of the return and left the stumble rate where the control's was
# (0.86 % of foot-time in both), so it did not test the hypothesis. Same policy, seed and
# iteration count as the control (configs/train/terrain_stage7.yaml):
#   hmloco train --config configs/train/terrain_stage7_stumble10.yaml --init-from assets/policies/terrain_walk_stage6.h5
defaults: [terrain_stage7_stumble.yaml]

rewards:
  feet_stumble: {weight: -10.0, ratio: 2.0}

runner:
  name: terrain_stage7_stumble10
