# The paper's grid-spacing study: which heightmap spacing a terrain policy needs, at the paper's
# extents (0.98 x 0.70 m, 0.2 m forward); 6..8 cm was best there, finer grids destabilised
# training, coarser ones missed stair edges.
#
# A full training per variant (stage 1 + stage 2: 3.6 h here) times 8 runs does not fit this
# machine, so the study is a short fine-tune at equal budget: every variant starts from the
# terrain walker (terrain_walk_stage2.h5, the walker the documented sweep used: its legs know stairs and boxes) with its heightmap columns
# reset to zero (init_zero: the 7 cm variant does not inherit the trained 7 cm heightmap), and
# has 400 iterations (7.5-15 min here) to learn to read its own grid, on the stage-2 terrain mix
# with start levels up to 5 (15 cm stairs). What it measures: how well each grid can be learned
# by a policy that already walks, not what a policy trained from scratch reaches with it. A
# blind variant (no heightmap in the actor) trains beside them as the control.
#   hmloco sweep --config configs/sweeps/grid_spacing.yaml --dry-run
base: ../train/terrain_stage2.yaml
init_from: ../../assets/policies/terrain_walk_stage2.h5
init_zero: [heightmap, heightmap_gt]
budget: {iterations: 400}
seeds: [1, 2]
set: {terrain.max_init_level: 5, runner.max_wall_clock_s: 0}
grid:
  heightmap.resolution: [0.04, 0.05, 0.07, 0.10]
# The control: the same fine-tune without a heightmap in the actor (the critic keeps its
# heightmap_gt, as in every variant), so a spacing's effect can be told from the fine-tune's.
variants:
  - {heightmap.enabled: false}
eval:
  episodes: 30
  suite:
    stairs_up_10cm: {terrain.types: [stairs_up], terrain.type_shares: [], terrain.step_min: 0.10, terrain.step_max: 0.10, terrain.curriculum: false}
    stairs_up_15cm: {terrain.types: [stairs_up], terrain.type_shares: [], terrain.step_min: 0.15, terrain.step_max: 0.15, terrain.curriculum: false}
    stairs_down_15cm: {terrain.types: [stairs_down], terrain.type_shares: [], terrain.step_min: 0.15, terrain.step_max: 0.15, terrain.curriculum: false}
    slope_up_0.3: {terrain.types: [slope_up], terrain.type_shares: [], terrain.slope_rise_min: 0.3, terrain.slope_rise_max: 0.3, terrain.curriculum: false}
    slope_down_0.3: {terrain.types: [slope_down], terrain.type_shares: [], terrain.slope_rise_min: 0.3, terrain.slope_rise_max: 0.3, terrain.curriculum: false}
    boxes_15cm: {terrain.types: [boxes], terrain.type_shares: [], terrain.box_min: 0.15, terrain.box_max: 0.15, terrain.curriculum: false}
    rough_8cm: {terrain.types: [rough], terrain.type_shares: [], terrain.rough_min: 0.08, terrain.rough_max: 0.08, terrain.curriculum: false}
