# Stage 10 of the terrain walker (issue 9): the shipped walker trained at the evaluation's
# difficulties instead of on the curriculum, one arm against stage 8's control
# (configs/train/terrain_stage8.yaml: same start, rewards, shares, seed and iterations):
#   hmloco train --config configs/train/terrain_stage10_fixed.yaml --init-from assets/policies/terrain_walk_stage7_stumble10.h5
# Why: the curriculum demotes a robot that survives 15 cm stairs up but climbs slowly (2.2 m of
# the 5 m its command asks for in 20 s), so the stairs-up column sits at level 3-3.5 (~11 cm
# risers) and trains little where the suite measures. Here every env draws one level of a
# narrowed range at reset and keeps it (terrain.curriculum: false, docs/terrain.md), the ranges
# centred a little below the suite's 15 cm stairs, 0.3 slope, 15 cm boxes and 8 cm rough ground.
# Result (docs/benchmarks.md, stage 10): no tile better, and the walker learns to hesitate at
# risers (stairs-up survivors climb 1.24 m in 20 s against the control's 3.07 m); not shipped.
defaults: [terrain_stage8.yaml]

terrain:
  curriculum: false
  step_min: 0.09          # risers 9..17 cm (the suite: 15 cm)
  step_max: 0.17
  slope_rise_min: 0.15    # rise over run 0.15..0.35 (the suite: 0.3)
  slope_rise_max: 0.35
  rough_min: 0.04         # peak to peak 4..9 cm (the suite: 8 cm)
  rough_max: 0.09
  box_min: 0.08           # boxes 8..17 cm (the suite: 15 cm)
  box_max: 0.17

runner:
  name: terrain_stage10_fixed
