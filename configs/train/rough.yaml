# Heightmap policy on the mixed-terrain curriculum (flat, slopes, rough, stairs, boxes) with the
# default 165-point ground-truth heightmap. Start from scratch or from the flat policy is not
# possible (the observation differs); train longer: --set ppo.max_iterations=6000.
defaults: [../env/default.yaml]

env:
  num_envs: 256

commands:
  vx_min: 0.0
  vx_max: 1.0

policy:
  actor_hidden_dims: [512, 256, 128]
  critic_hidden_dims: [512, 256, 128]
  activation: elu
  init_noise_std: 1.0

ppo:
  num_steps_per_env: 24
  learning_rate: 1.0e-3
  entropy_coef: 0.008
  max_iterations: 3000

runner:
  name: rough
  save_interval: 100
  seed: 1
