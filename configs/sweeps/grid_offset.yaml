# How far ahead the heightmap should reach: the grid's forward shift at the default 7 cm spacing
# and extents. The same design as grid_spacing.yaml (docs/results.md): a 400-iteration fine-tune
# of the terrain walker with its heightmap columns reset to zero, two seeds, the stage-2 terrain
# mix, evaluated on 7 fixed terrains. Not run here yet (5 x 2 runs, ~2 h on 2 cores).
#   hmloco sweep --config configs/sweeps/grid_offset.yaml --dry-run
base: ../train/terrain_stage2.yaml
init_from: ../../assets/policies/terrain_walk_stage2.h5
init_zero: [heightmap, heightmap_gt]
budget: {iterations: 400}
seeds: [1, 2]
set: {terrain.max_init_level: 5, runner.max_wall_clock_s: 0}
grid:
  heightmap.offset_x: [0.0, 0.1, 0.2, 0.3, 0.4]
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
