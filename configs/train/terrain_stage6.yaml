# Stage 6 of the terrain walker: continues stage 5 (configs/train/terrain_stage5.yaml), whose
# curriculum held stairs up at level ~3.5 of 10 (12 cm risers) for its last 1800 iterations
# while the other types sat at 4.5-6.9:
#   hmloco train --config configs/train/terrain_stage6.yaml --init-from STAGE5.h5
# One change against stage 5: the swing-height reward measures the foot's clearance over the
# highest terrain up to 15 cm ahead of it along its velocity (rewards.feet_swing_height.lookahead)
# instead of over the floor directly under it, which asked a swing towards a 15 cm riser to stay
# below the riser's edge while the toe (12 cm ahead of the foot origin) meets it. The equal-step
# control is the same run with lookahead 0 (docs/benchmarks.md, "Stage 6").
defaults: [terrain_stage5.yaml]

rewards:
  feet_swing_height: {weight: -20.0, target: 0.10, lookahead: 0.15}

ppo:
  max_iterations: 1600

runner:
  name: terrain_stage6
  seed: 7
  max_wall_clock_s: 3600
