# Stage 15 of the terrain walker: the swing-height target raised from 0.10 to 0.15 m, the height
# of the suite's risers, on the stage 11 walker. Of the stage 11 walker's 67 stairs-up falls on 500
# fresh-seed episodes, 31 happen while climbing and 28 on the level ground at the foot of the
# steps; a swing that only reaches 10 cm over the floor under the foot has to be lifted late over a
# 15 cm riser, and the toe meets the riser's edge. Everything else is stage 12's equal-step
# control (configs/train/terrain_stage12_control.yaml: same start, seed, steps and recipe):
#   hmloco train --config configs/train/terrain_stage15_swing_height.yaml --init-from assets/policies/terrain_walk_stage11.h5
defaults: [terrain_stage12_control.yaml]

rewards:
  feet_swing_height: {weight: -20.0, target: 0.15}

runner:
  name: terrain_stage15_swing_height
