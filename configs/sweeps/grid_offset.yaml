# How far ahead the heightmap should reach: the grid's forward shift at the default 7 cm spacing
# and extents, from the same blind walker (every variant's heightmap columns start at zero), two
# seeds each, 300 iterations, on the terrain suite.
#   hmloco sweep --config configs/sweeps/grid_offset.yaml --dry-run
base: ../train/terrain.yaml
init_from: ../../assets/policies/flat_walk.h5
budget: {iterations: 300}
seeds: [1, 2]
grid:
  heightmap.offset_x: [0.0, 0.1, 0.2, 0.3, 0.4]
eval:
  episodes: 20
  suite:
    stairs_up_15cm: {terrain.types: [stairs_up], terrain.step_min: 0.15, terrain.step_max: 0.15, terrain.curriculum: false}
    stairs_down_15cm: {terrain.types: [stairs_down], terrain.step_min: 0.15, terrain.step_max: 0.15, terrain.curriculum: false}
    slope_up_0.3: {terrain.types: [slope_up], terrain.slope_rise_min: 0.3, terrain.slope_rise_max: 0.3, terrain.curriculum: false}
    boxes_15cm: {terrain.types: [boxes], terrain.box_min: 0.15, terrain.box_max: 0.15, terrain.curriculum: false}
    rough_8cm: {terrain.types: [rough], terrain.rough_min: 0.08, terrain.rough_max: 0.08, terrain.curriculum: false}
