# The closed-loop fine-tune of configs/train/terrain_eds_dagger.yaml with half of the envs on the
# exact heights (issue 12, docs/results.md "Closed loop"): envs 0-127 read the DAgger round-2
# EDS, envs 128-255 the ground truth (heightmap.eds_env_share), so the walker trains on the EDS's
# rounded stair edges without losing the sharp ones from view. Same wall-clock cap as the pure
# EDS run; half the sensor cost buys more env steps in it.
#   hmloco train --config configs/train/terrain_eds_mixed.yaml --init-from assets/policies/terrain_walk_stage7_stumble10.h5
# Measured (docs/results.md, Closed loop): 9.19M steps in the 80 min; 36 % falls with the EDS vs
# 18 % with the ground truth, a wider gap than the pure EDS fine-tune's 32 vs 24 %.
# Evaluate it with --set heightmap.eds_env_share=1 (every env on the EDS), as
# scripts/closed_loop_results.sh does.
defaults: [terrain_eds_dagger.yaml]

heightmap:
  eds_env_share: 0.5

runner:
  name: terrain_eds_mixed
  seed: 11
