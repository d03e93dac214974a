# The config terrain_walk_stage11.h5 (shipped as terrain_walk.h5 until the snapshot average replaced it) was trained with (also stored inside the .h5): stage 11,
# configs/train/terrain_stage11_long.yaml resolved, warm-started from
# terrain_walk_stage7_stumble10.h5 (stage 7); the shipped weights are its iteration-1000 snapshot
# (6.14M env steps), chosen among the run's snapshots on the five-column suite and confirmed on
# fresh seeds (docs/benchmarks.md: "Stage 11"):
#   hmloco export-policy --checkpoint runs/terrain-stage11-long/model_1000.h5 --out assets/policies/terrain_walk_stage11.h5
robot:
  mjcf: assets/g1/g1.xml
  action_scale: 0.25
  spawn_height: 0.79
  base_body: pelvis
  torso_body: torso_link
  foot_bodies: [left_ankle_roll_link, right_ankle_roll_link]
  joints:
    - {name: left_hip_pitch, default_pos: -0.1, kp: 100, kd: 2}
    - {name: left_hip_roll, default_pos: 0.0, kp: 100, kd: 2}
    - {name: left_hip_yaw, default_pos: 0.0, kp: 100, kd: 2}
    - {name: left_knee, default_pos: 0.3, kp: 150, kd: 4}
    - {name: left_ankle_pitch, default_pos: -0.2, kp: 40, kd: 2}
    - {name: left_ankle_roll, default_pos: 0.0, kp: 40, kd: 2}
    - {name: right_hip_pitch, default_pos: -0.1, kp: 100, kd: 2}
    - {name: right_hip_roll, default_pos: 0.0, kp: 100, kd: 2}
    - {name: right_hip_yaw, default_pos: 0.0, kp: 100, kd: 2}
    - {name: right_knee, default_pos: 0.3, kp: 150, kd: 4}
    - {name: right_ankle_pitch, default_pos: -0.2, kp: 40, kd: 2}
    - {name: right_ankle_roll, default_pos: 0.0, kp: 40, kd: 2}
    - {name: waist_yaw, default_pos: 0.0, kp: 200, kd: 5}
    - {name: left_shoulder_pitch, default_pos: 0.3, kp: 40, kd: 1}
    - {name: left_shoulder_roll, default_pos: 0.25, kp: 40, kd: 1}
    - {name: left_shoulder_yaw, default_pos: 0.0, kp: 40, kd: 1}
    - {name: left_elbow, default_pos: 0.97, kp: 40, kd: 1}
    - {name: left_wrist_roll, default_pos: 0.15, kp: 40, kd: 1}
    - {name: right_shoulder_pitch, default_pos: 0.3, kp: 40, kd: 1}
    - {name: right_shoulder_roll, default_pos: -0.25, kp: 40, kd: 1}
    - {name: right_shoulder_yaw, default_pos: 0.0, kp: 40, kd: 1}
    - {name: right_elbow, default_pos: 0.97, kp: 40, kd: 1}
    - {name: right_wrist_roll, default_pos: -0.15, kp: 40, kd: 1}
env:
  num_envs: 256
  seed: 0
  threads: 0
  episode_length_s: 20.0
sim:
  dt: 0.005
  decimation: 4
  iterations: 10
  solver: newton
  cone: pyramidal
  analytic_sphere_hfield: true
terrain:
  mode: curriculum
  types: [flat, slope_up, slope_down, rough, stairs_up, stairs_down, boxes]
  num_levels: 10
  tile_size: 8.0
  resolution: 0.05
  border: 2.0
  seed: 1
  curriculum: true
  max_init_level: 5
  type_shares: [1, 1, 1, 1, 8, 4, 2]
heightmap:
  enabled: true
  source: ground_truth
  length: 0.98
  width: 0.70
  resolution: 0.07
  offset_x: 0.2
  clip: 1.0
  base_offset: 0.78
commands:
  vx_min: 0.0
  vx_max: 1.0
  vy_min: -0.3
  vy_max: 0.3
  wz_min: -1.0
  wz_max: 1.0
  resample_s: 10.0
  standing_share: 0.02
  heading_mode: true
  gait_period_s: 0.8
  heading_stiffness: 0.5
rewards:
  track_lin_vel_xy_exp:
    weight: 1.0
    std: 0.5
  track_ang_vel_z_exp:
    weight: 1.0
    std: 0.5
  lin_vel_z_l2: 0.0
  ang_vel_xy_l2: -0.05
  flat_orientation_l2: -1.0
  dof_torques_l2:
    weight: -2.0e-6
    joints: hip,knee
  dof_acc_l2:
    weight: -1.0e-7
    joints: hip,knee
  action_rate_l2: -0.005
  dof_pos_limits:
    weight: -1.0
    joints: ankle
  termination: -200.0
  feet_air_time:
    weight: 0.75
    threshold: 0.4
  feet_air_time_symmetry:
    weight: -1.0
    clip: 0.5
  feet_slide: -0.1
  joint_deviation_hip:
    term: joint_deviation
    weight: -0.1
    joints: hip_yaw,hip_roll
  joint_deviation_arms:
    term: joint_deviation
    weight: -0.1
    joints: shoulder,elbow,wrist
  joint_deviation_torso:
    term: joint_deviation
    weight: -0.1
    joints: waist
  feet_gait:
    weight: 0.2
    stance_share: 0.55
  feet_swing_height:
    weight: -20.0
    target: 0.10
  feet_stumble:
    weight: -10.0
    ratio: 2.0
  feet_edge:
    weight: -1.0e-6
    drop: 0.07
observations:
  policy:
    history: 1
    noise: true
    terms:
      - {name: base_lin_vel, noise: 0.1}
      - {name: base_ang_vel, scale: 0.25, noise: 0.2}
      - {name: projected_gravity, noise: 0.05}
      - {name: velocity_commands}
      - {name: gait_phase}
      - {name: joint_pos_rel, noise: 0.01}
      - {name: joint_vel, scale: 0.05, noise: 1.5}
      - {name: last_action}
      - {name: heightmap, scale: 5.0}
  critic:
    history: 1
    noise: false
    terms:
      - {name: base_lin_vel}
      - {name: base_ang_vel, scale: 0.25}
      - {name: projected_gravity}
      - {name: velocity_commands}
      - {name: gait_phase}
      - {name: joint_pos_rel}
      - {name: joint_vel, scale: 0.05}
      - {name: last_action}
      - {name: heightmap_gt, scale: 5.0}
terminations:
  illegal_contact_bodies: [pelvis, torso_link]
  min_base_height: 0.3
  max_tilt: 1.0
policy:
  actor_hidden_dims: [256, 128, 128]
  critic_hidden_dims: [256, 128, 128]
  activation: elu
  init_noise_std: 0.5
  actor_obs_normalization: false
  critic_obs_normalization: false
ppo:
  num_steps_per_env: 24
  num_learning_epochs: 5
  num_mini_batches: 4
  learning_rate: 1.0e-4
  schedule: adaptive
  desired_kl: 0.01
  entropy_coef: 0.003
  gamma: 0.99
  lam: 0.95
  max_iterations: 10000
runner:
  name: terrain_stage11_long
  save_interval: 1000
  seed: 11
  max_wall_clock_s: 6900
