# Stage 2 of the second blind baseline: configs/train/terrain_blind_stage2.yaml without the paper's
# gait shaping (the foot air-time symmetry term and the foot slide penalty), continuing the
# no-shaping stage 1 (configs/train/terrain_blind_no_shaping.yaml) with the same budget:
#   hmloco train --config configs/train/terrain_blind_no_shaping_stage2.yaml \
#     --init-from runs/<no-shaping stage 1>/checkpoint.h5
defaults: [terrain_blind_stage2.yaml]

rewards:
  feet_air_time_symmetry: 0.0
  feet_slide: 0.0

runner:
  name: terrain-blind-no-shaping-stage2
