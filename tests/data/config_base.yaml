# Parent of config_child.yaml (tests/app/config_test.cc): composition by `defaults`.
env:
  num_envs: 8
  seed: 3
terrain:
  num_levels: 3
  tile_size: 6.0
  types: [flat, rough]
rewards:
  feet_slide: -0.1
  track_lin_vel_xy_exp: {weight: 1.0, std: 0.5}
