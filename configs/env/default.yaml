# The default environment: the mixed-terrain curriculum with the default 165-point heightmap.
# Composition: `defaults` files load first and are deep-merged; this file's keys override them;
# `--set dotted.key=value` overrides last. Every key is checked: an unknown one is an error.
defaults: [../robot/g1.yaml]

env:
  num_envs: 64
  seed: 0
  threads: 0              # 0 = all cores (OpenMP)
  episode_length_s: 20.0

sim:
  dt: 0.005
  decimation: 4           # 50 Hz control
  iterations: 10
  solver: newton
  cone: pyramidal
  analytic_sphere_hfield: false   # closed-form foot contacts on heightfields (bench env --analytic-ab)

terrain:
  mode: curriculum
  types: [flat, slope_up, slope_down, rough, stairs_up, stairs_down, boxes]
  num_levels: 10
  tile_size: 8.0
  resolution: 0.05
  border: 2.0
  seed: 1
  curriculum: true
  max_init_level: 2

# Heightmap values: terrain height - base height + base_offset (0.78, the base-height target),
# so flat ground under a robot standing at its target height reads 0; positive = terrain above
# the nominal ground (a step up). Clipped to +-clip.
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
  vy_min: -0.5
  vy_max: 0.5
  wz_min: -1.0
  wz_max: 1.0
  resample_s: 10.0
  standing_share: 0.02
  heading_mode: false

# Weights as in Isaac Lab's rough G1 task; the sign and scale live here, terms are magnitudes.
rewards:
  track_lin_vel_xy_exp: {weight: 1.0, std: 0.5}
  track_ang_vel_z_exp: {weight: 2.0, std: 0.5}
  lin_vel_z_l2: 0.0
  ang_vel_xy_l2: -0.05
  flat_orientation_l2: -1.0
  dof_torques_l2: -1.5e-7
  dof_acc_l2: -1.25e-7
  action_rate_l2: -0.005
  dof_pos_limits: -1.0
  termination: -200.0
  feet_air_time: {weight: 0.25, threshold: 0.4}
  feet_air_time_symmetry: -0.5
  feet_slide: -0.1
  joint_deviation_hip: {term: joint_deviation, weight: -0.1, joints: "hip_yaw,hip_roll"}
  joint_deviation_arms: {term: joint_deviation, weight: -0.1, joints: "shoulder,elbow,wrist"}
  joint_deviation_torso: {term: joint_deviation, weight: -0.1, joints: "waist"}

observations:
  policy:
    history: 1
    noise: true
    terms:
      - {name: base_ang_vel, scale: 0.25, noise: 0.2}
      - {name: projected_gravity, noise: 0.05}
      - {name: velocity_commands}
      - {name: joint_pos_rel, noise: 0.01}
      - {name: joint_vel, scale: 0.05, noise: 1.5}
      - {name: last_action}
      - {name: heightmap, noise: 0.0}
  critic:
    history: 1
    noise: false
    terms:
      - {name: base_lin_vel}
      - {name: base_ang_vel, scale: 0.25}
      - {name: projected_gravity}
      - {name: velocity_commands}
      - {name: joint_pos_rel}
      - {name: joint_vel, scale: 0.05}
      - {name: last_action}
      - {name: heightmap_gt}

terminations:
  illegal_contact_bodies: [pelvis, torso_link]
  min_base_height: 0.3
  max_tilt: 1.0
