# The default environment on a small terrain (2 levels of 4 m tiles) with 2 envs, for tests.
defaults: [../../configs/env/default.yaml]
env:
  num_envs: 2
  threads: 2
terrain:
  num_levels: 2
  tile_size: 4.0
  border: 1.0
  platform: 1.5
  max_init_level: 1
