# The paper's grid-spacing study: which heightmap spacing a terrain policy needs, at the paper's
# extents (0.98 x 0.70 m, 0.2 m forward); 6..8 cm was best there, finer grids destabilised
# training, coarser ones missed stair edges. Every variant starts from the same blind walker
# (flat_walk.h5: the heightmap columns of every grid start at zero, so no variant inherits a
# trained heightmap), trains the same budget with two seeds, and is evaluated on the terrain
# suite. 300 iterations are a short fine-tune (~12 min here, ~2.4 h for the 12 runs), far below
# the terrain walker's 2854: a comparison at equal, small budgets.
#   hmloco sweep --config configs/sweeps/grid_spacing.yaml --dry-run
base: ../train/terrain.yaml
init_from: ../../assets/policies/flat_walk.h5
budget: {iterations: 300}
seeds: [1, 2]
grid:
  heightmap.resolution: [0.04, 0.05, 0.06, 0.07, 0.08, 0.10]
eval:
  episodes: 20
  suite:
    stairs_up_15cm: {terrain.types: [stairs_up], terrain.step_min: 0.15, terrain.step_max: 0.15, terrain.curriculum: false}
    stairs_down_15cm: {terrain.types: [stairs_down], terrain.step_min: 0.15, terrain.step_max: 0.15, terrain.curriculum: false}
    slope_up_0.3: {terrain.types: [slope_up], terrain.slope_rise_min: 0.3, terrain.slope_rise_max: 0.3, terrain.curriculum: false}
    boxes_15cm: {terrain.types: [boxes], terrain.box_min: 0.15, terrain.box_max: 0.15, terrain.curriculum: false}
    rough_8cm: {terrain.types: [rough], terrain.rough_min: 0.08, terrain.rough_max: 0.08, terrain.curriculum: false}
