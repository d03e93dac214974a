# Blind policy on flat ground (a plane), sized to show clear learning within ~10 minutes on a
# 2-core machine. The full recipe is one option away: --set ppo.max_iterations=1800
# (docs/benchmarks.md has the run and what made the difference).
defaults: [../env/default.yaml]

env:
  num_envs: 256
  episode_length_s: 20.0

terrain:
  mode: plane
  curriculum: false

heightmap:
  enabled: false

# Forward walking with some sidestep and turning (Isaac Lab's G1 trains vx 0..1, vy 0).
commands:
  vx_min: 0.0
  vx_max: 1.0
  vy_min: -0.3
  vy_max: 0.3
  wz_min: -1.0
  wz_max: 1.0
  gait_period_s: 0.8

# Isaac Lab G1 flat weights (sign and scale here, terms are magnitudes).
rewards:
  track_lin_vel_xy_exp: {weight: 1.0, std: 0.5}
  track_ang_vel_z_exp: {weight: 1.0, std: 0.5}
  lin_vel_z_l2: -0.2
  ang_vel_xy_l2: -0.05
  flat_orientation_l2: -1.0
  dof_torques_l2: {weight: -2.0e-6, joints: "hip,knee"}
  dof_acc_l2: {weight: -1.0e-7, joints: "hip,knee"}
  action_rate_l2: -0.005
  dof_pos_limits: {weight: -1.0, joints: "ankle"}
  termination: -200.0
  feet_air_time: {weight: 0.75, threshold: 0.4}
  feet_air_time_symmetry: {weight: -1.0, clip: 0.5}
  feet_slide: -0.1
  # The gait clock: feet contacts that follow gait_phase (stance 55 % of the 0.8 s period).
  feet_gait: {weight: 0.2, stance_share: 0.55}

# The actor sees its own base velocity (noisy, as in Isaac Lab's velocity task) and the gait
# clock; the critic the same without noise.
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

policy:
  actor_hidden_dims: [256, 128, 128]
  critic_hidden_dims: [256, 128, 128]
  activation: elu
  init_noise_std: 0.5     # 1.0 (Isaac Lab's) kept the std at ~1 for 1100 iterations here
  actor_obs_normalization: false
  critic_obs_normalization: false

ppo:
  num_steps_per_env: 24
  num_learning_epochs: 5
  num_mini_batches: 4
  learning_rate: 1.0e-3
  schedule: adaptive
  desired_kl: 0.01
  entropy_coef: 0.003
  gamma: 0.99
  lam: 0.95
  max_iterations: 400

runner:
  name: flat
  save_interval: 50
  seed: 1
