# Blind policy on flat ground (a plane), sized to show clear learning within ~10 minutes on a
# 2-core machine. The full recipe is one option away: --set ppo.max_iterations=3000.
defaults: [../env/default.yaml]

env:
  num_envs: 256
  episode_length_s: 20.0

terrain:
  mode: plane
  curriculum: false

heightmap:
  enabled: false

commands:
  vx_min: -1.0
  vx_max: 1.0
  vy_min: -0.5
  vy_max: 0.5
  wz_min: -1.0
  wz_max: 1.0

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

observations:
  critic:
    terms:
      - {name: base_lin_vel}
      - {name: base_ang_vel, scale: 0.25}
      - {name: projected_gravity}
      - {name: velocity_commands}
      - {name: joint_pos_rel}
      - {name: joint_vel, scale: 0.05}
      - {name: last_action}

policy:
  actor_hidden_dims: [256, 128, 128]
  critic_hidden_dims: [256, 128, 128]
  activation: elu
  init_noise_std: 1.0
  actor_obs_normalization: false
  critic_obs_normalization: false

ppo:
  num_steps_per_env: 24
  num_learning_epochs: 5
  num_mini_batches: 4
  learning_rate: 1.0e-3
  schedule: adaptive
  desired_kl: 0.01
  entropy_coef: 0.008
  gamma: 0.99
  lam: 0.95
  max_iterations: 300

runner:
  name: flat
  save_interval: 50
  seed: 1
