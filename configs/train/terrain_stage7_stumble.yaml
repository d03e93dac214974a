# The stumble arm of stage 7: configs/train/terrain_stage7.yaml (the control) with legged_gym's
# stumble penalty switched on, from the same policy, seed and iteration count:
#   hmloco train --config configs/train/terrain_stage7_stumble.yaml --init-from assets/policies/terrain_walk_stage6.h5
# The hypothesis: stairs up (24 % falls at 15 cm) fails where a swinging toe meets a riser;
# feet_stumble counts feet the terrain pushes more sideways than up (|F_xy| > 2 |F_z|), which
# a tread never does (friction stays under mu = 1) and a riser does. Weight -1: a foot against
# a riser for a whole second costs as much as a second of perfect velocity tracking earns.
defaults: [terrain_stage7.yaml]

rewards:
  feet_stumble: {weight: -1.0, ratio: 2.0}

runner:
  name: terrain_stage7_stumble
