# Stage 17 of the terrain walker: the actor sees its last three observation frames (0.06 s)
# instead of one. A humanoid's policy cannot read which foot is loaded or whether a step slipped
# from one frame of joint angles; a short history shows them as changes (Humanoid-Gym stacks
# frames for the same reason). With --init-from the newest frame takes the stage 11 walker's
# columns and the two older frames start at zero, so at iteration 0 it acts as that walker.
# Everything else is stage 12's equal-step control (configs/train/terrain_stage12_control.yaml:
# same start, seed, steps and recipe):
#   hmloco train --config configs/train/terrain_stage17_actor_history.yaml --init-from assets/policies/terrain_walk_stage11.h5
defaults: [terrain_stage12_control.yaml]

observations:
  policy:
    history: 3

runner:
  name: terrain_stage17_actor_history
