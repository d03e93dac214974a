# Stage 6's lever (docs/benchmarks.md, "Stage 6"): stage 5 continued for 1600 iterations as in
# configs/train/terrain_stage6.yaml, with one change: the swing-height reward measures the foot's
# clearance over the highest terrain up to 15 cm ahead of it along its velocity
# (rewards.feet_swing_height.lookahead) instead of over the floor directly under it, which asks a
# swing towards a 15 cm riser to stay below the riser's edge while the toe (12 cm ahead of the
# foot origin) meets it. Stage 5 had held stairs up at curriculum level ~3.5 for 1800 iterations.
#   hmloco train --config configs/train/terrain_stage6_lookahead.yaml --init-from assets/policies/terrain_walk_stage5.h5
# Result: no fewer falls than terrain_stage6.yaml at equal steps (not shipped).
defaults: [terrain_stage6.yaml]

rewards:
  feet_swing_height: {weight: -20.0, target: 0.10, lookahead: 0.15}

runner:
  name: terrain_stage6_lookahead
