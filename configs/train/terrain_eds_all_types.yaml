# The closed-loop fine-tune of configs/train/terrain_eds_dagger.yaml on an EDS whose training data
# holds every terrain type (issue 12, docs/results.md "Closed loop"). The policy-recorded datasets
# behind terrain_eds_dagger.yaml's EDS came from 4 envs, each kept on one of the first four types
# (flat, slopes, rough): no stairs down, no boxes, under 2 % stairs up. Recorded again with 7 envs
# (one per type) by the shipped walker, DAgger rounds 1 and 2 on top;
# assets/perception/eds_terrain_walk_all_types.h5 is round 2's model (runs/closed-loop-v2/
# eds-dagger2), built by the command in docs/results.md ("The policy-recorded datasets held no
# stairs and no boxes"), and the run is
#   hmloco train --config configs/train/terrain_eds_all_types.yaml \
#     --init-from assets/policies/terrain_walk_stage7_stumble10.h5
# The iteration count is the first fine-tune's (its 80-minute cap ended it at 803), so the two
# compare at equal env steps (4.93M), from the same seed (10).
defaults: [terrain_eds_dagger.yaml]

heightmap:
  eds_model: assets/perception/eds_terrain_walk_all_types.h5

runner:
  name: terrain_eds_all_types
  max_wall_clock_s: 5400  # a safety cap; the 803 iterations took 88 min here

ppo:
  max_iterations: 803
