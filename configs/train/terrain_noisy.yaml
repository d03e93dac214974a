# The terrain walker fine-tuned on a noisy heightmap (the closed-loop comparison of
# docs/results.md): continues the ground-truth walker's stage 4 with the policy's heightmap
# from the `noisy` source, the critic keeping the exact heightmap_gt:
#   hmloco train --config configs/train/terrain_noisy.yaml --init-from assets/policies/terrain_walk_stage4.h5
# The noise: the paper's 2 cm Gaussian per cell and step, plus a 2 cm per-episode offset (the
# robustness curves show a constant bias, not per-cell noise, is what makes the ground-truth
# walker fall, and the closed-loop EDS's error is mostly a bias).
defaults: [terrain_stage4.yaml]

heightmap:
  source: noisy
  noise:
    std: 0.02
    offset_std: 0.02

runner:
  name: terrain_noisy
  seed: 5
  max_wall_clock_s: 1500
