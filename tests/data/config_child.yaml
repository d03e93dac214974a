# Child of config_base.yaml: scalars and lists replace the parent's, maps merge key by key.
defaults: [config_base.yaml]
env:
  num_envs: 4
terrain:
  types: [boxes]
rewards:
  track_lin_vel_xy_exp: {std: 0.25}
  feet_air_time: {weight: 0.5, threshold: 0.3}
