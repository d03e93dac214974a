# The edge arm of stage 8: configs/train/terrain_stage8.yaml with feet_edge at weight -1 (per
# stance foot whose sole straddles more than 7 cm of terrain height, per second: a foot half over
# a riser or box edge). Same policy, seed and iteration count as the control:
#   hmloco train --config configs/train/terrain_stage8_edge.yaml --init-from assets/policies/terrain_walk_stage7_stumble10.h5
defaults: [terrain_stage8.yaml]

rewards:
  feet_edge: {weight: -1.0, drop: 0.07}

runner:
  name: terrain_stage8_edge
