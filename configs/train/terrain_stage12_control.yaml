# The equal-step control for stage 12 (configs/train/terrain_stage12_symmetry.yaml): the same
# start, seed, steps and recipe without the symmetry augmentation.
#   hmloco train --config configs/train/terrain_stage12_control.yaml --init-from assets/policies/terrain_walk_stage11.h5
defaults: [terrain_stage12_symmetry.yaml]

symmetry:
  data_augmentation: false

runner:
  name: terrain_stage12_control
