# Stage 9 of the terrain walker: the shipped walker (assets/policies/terrain_walk_stage7_stumble10.h5) widened to
# the 512-256-128 networks of legged_gym's and Isaac Lab's rough-terrain recipes, against the
# equal-step control of stage 8 (configs/train/terrain_stage8.yaml: the same walker, shares,
# rewards, seed and 2000 iterations at 256-128-128). --init-widen keeps the trained units and adds
# new ones with zero outgoing weights, so iteration 0 acts as the shipped walker:
#   hmloco train --config configs/train/terrain_stage9_wide.yaml --init-from assets/policies/terrain_walk_stage7_stumble10.h5 --init-widen
# Measured (docs/benchmarks.md, Stage 9): 52 min vs the control's 31, 14 % pooled falls vs 9 %,
# inside the seed spread: no gain at equal steps.
defaults: [terrain_stage8.yaml]

policy:
  actor_hidden_dims: [512, 256, 128]
  critic_hidden_dims: [512, 256, 128]

runner:
  name: terrain_stage9_wide
