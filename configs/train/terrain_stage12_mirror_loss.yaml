# Stage 12's second symmetry arm: the mirror loss instead of the mirrored samples. A walker
# trained without symmetry acts far from mirrored on mirrored states, so in the augmented batch
# almost every mirrored sample's PPO ratio sits outside the clip range; the mirror loss pulls the
# actor towards mirror symmetry directly. Same start, seed, steps and recipe as the other arms:
#   hmloco train --config configs/train/terrain_stage12_mirror_loss.yaml --init-from assets/policies/terrain_walk_stage11.h5
defaults: [terrain_stage12_symmetry.yaml]

symmetry:
  data_augmentation: false
  mirror_loss_coef: 1.0

runner:
  name: terrain_stage12_mirror_loss
