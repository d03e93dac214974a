# Heightmap policy on the mixed-terrain curriculum (flat, slopes, rough, stairs, boxes) with the
# default 165-point ground-truth heightmap. Start from scratch or from the flat policy is not
# possible (the observation differs); train longer: --set ppo.max_iterations=6000.
defaults: [../env/default.yaml]

env:
  num_envs: 256

commands:
  vx_min: 0.0
  vx_max: 1.0
  vy_min: -0.3
  vy_max: 0.3
  gait_period_s: 0.8

# The flat recipe's additions (docs/benchmarks.md): the gait clock and the actor's own base
# velocity; the heightmap as in the default env.
rewards:
  feet_gait: {weight: 0.2, stance_share: 0.55}

observations:
  policy:
    terms:
      - {name: base_lin_vel, noise: 0.1}
      - {name: base_ang_vel, scale: 0.25, noise: 0.2}
      - {name: projected_gravity, noise: 0.05}
      - {name: velocity_commands}
      - {name: gait_phase}
      - {name: joint_pos_rel, noise: 0.01}
      - {name: joint_vel, scale: 0.05, noise: 1.5}
      - {name: last_action}
      - {name: heightmap}
  critic:
    terms:
      - {name: base_lin_vel}
      - {name: base_ang_vel, scale: 0.25}
      - {name: projected_gravity}
      - {name: velocity_commands}
      - {name: gait_phase}
      - {name: joint_pos_rel}
      - {name: joint_vel, scale: 0.05}
      - {name: last_action}
      - {name: heightmap_gt}

policy:
  actor_hidden_dims: [512, 256, 128]
  critic_hidden_dims: [512, 256, 128]
  activation: elu
  init_noise_std: 0.5

ppo:
  num_steps_per_env: 24
  learning_rate: 1.0e-3
  entropy_coef: 0.003
  max_iterations: 3000

runner:
  name: rough
  save_interval: 100
  seed: 1
