# The second blind baseline: terrain_blind.yaml without the paper's gait shaping (the foot
# air-time symmetry term and the foot slide penalty), i.e. the row the paper's reward additions
# are measured against.
defaults: [terrain_blind.yaml]

rewards:
  feet_air_time_symmetry: 0.0
  feet_slide: 0.0

runner:
  name: terrain-blind-no-shaping
