# Stage 14 of the terrain walker, second arm: smaller policy steps at the same batch. Stage 12's
# control spends 37 % of its iterations at the adaptive schedule's learning-rate floor (1e-5)
# with a KL of 0.015 per iteration there, so the walker keeps moving by a fixed amount every
# update however good it is. Here the schedule aims at half the KL (desired_kl 0.005, rsl_rl's
# rule: lr / 1.5 above 2 x desired) with a floor ten times lower so it can get there; everything
# else, start, seed and steps included, is stage 12's equal-step control
# (configs/train/terrain_stage12_control.yaml):
#   hmloco train --config configs/train/terrain_stage14_small_steps.yaml --init-from assets/policies/terrain_walk_stage11.h5
defaults: [terrain_stage12_control.yaml]

ppo:
  desired_kl: 0.005
  min_lr: 1.0e-6

runner:
  name: terrain_stage14_small_steps
