# The perception dataset (`hmloco dataset`): the scripted kinematic walk (or --checkpoint POLICY)
# over the whole terrain curriculum, every type and level, recording at 10 Hz the clean depth
# image, the filtered LiDAR range image and mask, the 15-d state and the ground-truth heightmap
# (layout: perception/dataset/dataset_format.h). Sized to finish in about 10 minutes on the
# 2-core development machine (measured ~60 samples/s with 4 envs on a loaded host: 32000 frames
# in ~9 min, ~1.4 GB at ~45 KB/frame); the paper's scale is `--samples 400000` (or
# dataset.samples).
defaults: [../env/default.yaml]

env:
  num_envs: 4        # sequences recorded in parallel (one sensor rig each); with --checkpoint
                     # each env stays on one terrain type: use one per type (7) or more
  threads: 0         # 0 = all cores

terrain:
  mode: curriculum
  types: [flat, slope_up, slope_down, rough, stairs_up, stairs_down, boxes]
  num_levels: 10
  curriculum: false  # the scripted walk visits every tile in a seeded shuffle

# The simulated sensors (envs/sensors/sensor_config.h has every field and its default).
sensors:
  depth:
    width: 160
    height: 120
    hfov_deg: 75.0
    vfov_deg: 62.0
    min_range: 0.1
    max_range: 3.0
  lidar:
    points_per_frame: 20000
    elevation_min_deg: -7.0
    elevation_max_deg: 52.0
    blind_zone: 0.1
  range_image:
    width: 276
    height: 40
    min_range: 0.2
    max_range: 3.0
  lidar_noise:
    range_std: 0.02
    dropout_prob: 0.01

dataset:
  samples: 32000         # frames, rounded up to whole episodes (500 episodes)
  sequence_length: 64    # 6.4 s episodes at 10 Hz, then a respawn on the next tile
  frame_rate: 10.0
  train_share: 0.70      # split by episode
  val_share: 0.15
  split_seed: 0
  seed: 0
  compression: 2         # deflate level
  chunk_frames: 8
  preview_frames: 4
  walk:
    height: 0.75         # base above the smoothed ground
    height_jitter: 0.0   # per-episode base height offset, uniform +-m (e.g. 0.05)
    pitch_jitter: 0.0    # per-episode pitch offset, uniform +-rad (e.g. 0.05)
    vx_min: 0.2
    vx_max: 1.0
    vy_max: 0.3
    wz_max: 0.8
    gait_frequency: 0.9
    bob_amplitude: 0.02
