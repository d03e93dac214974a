# The terrain walker fine-tuned in the closed loop (issue 12, docs/results.md "Closed loop"): the
# policy's heightmap is the EDS's prediction from the simulated depth camera and LiDAR (10 Hz
# frames, the prediction held between them), the critic keeps the exact heightmap_gt:
#   hmloco train --config configs/train/terrain_eds.yaml --init-from assets/policies/terrain_walk_stage4.h5
# The EDS (assets/perception/eds_terrain_walk.h5) is the one trained on the terrain walker's own
# recording (scripts/closed_loop_results.sh: `hmloco dataset --checkpoint`, then pretrain-ae and
# train-eds; 1.45 cm MAE on its test split, 3.8 cm in the loop). An env step costs ~8x the
# ground-truth step (docs/benchmarks.md), so the budget buys ~1/8 of the env steps.
defaults: [terrain_stage4.yaml]

heightmap:
  source: eds
  eds_model: assets/perception/eds_terrain_walk.h5

runner:
  name: terrain_eds
  seed: 6
  max_wall_clock_s: 2400
