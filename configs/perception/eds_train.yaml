# EDS training (docs/design.md, Perception), both stages; fields and meanings:
# perception/eds/training/training_config.h. Image sizes, the heightmap grid and the
# normalization (state mean/std, height offset/scale) come from the dataset.
#   hmloco pretrain-ae --modality depth --dataset ds.h5      stage 1, section autoencoder:
#   hmloco pretrain-ae --modality lidar --dataset ds.h5
#   hmloco train-eds --dataset ds.h5 --modalities depth,lidar \
#       --depth-ae RUN/autoencoder_depth.h5 --lidar-ae RUN/autoencoder_lidar.h5   section eds:
# Sized so that a ~8000-frame dataset (`hmloco dataset --samples 8000`) trains in a few minutes
# per stage on the 2-core development machine (timings below); raise epochs for better models.

autoencoder:
  epochs: 4              # full-size depth: ~7 ms thread-CPU per frame and epoch, so ~40 s per
                         # epoch for 5600 train frames (LiDAR ~40 % less); ~2x wall on a busy host
  batch_size: 32         # frames
  lr: 1.0e-3             # AdamW
  weight_decay: 1.0e-4
  grad_clip: 1.0         # max global gradient norm (0 = off)
  plateau_patience: 2    # ReduceLrOnPlateau on the validation loss
  plateau_factor: 0.5
  min_lr: 1.0e-5
  seed: 0
  threads: 0             # OpenMP threads (im2col), 0 = all cores
  max_train_frames: 20000  # train frames held in memory; more: a seeded subset of whole episodes
  max_val_frames: 512      # evenly spaced validation frames, corrupted once (fixed seed)
  preview_frames: 4        # rows of reconstruction.png
  corruption:              # the paper: 1 cm Gaussian noise, occlusions up to 3 % of the image
    noise_std: 0.01        # m, on the depth / range channel
    occlusion_max_share: 0.03
    occlusion_max_rects: 3 # zeroed rectangles per frame (1..3, together <= the share)
  depth:                   # encoder (and mirrored decoder) architecture
    downsample: 1          # average pooling before the encoder (120 x 160 stays full size)
    input_offset: 1.5      # enters as (depth - offset) / scale
    input_scale: 1.5
    conv_channels: [16, 32, 32, 32]   # 4 stride-2 3x3 convolutions
    latent_dim: 256
    activation: elu
  lidar:
    downsample: 1
    input_offset: 1.6
    input_scale: 1.4
    conv_channels: [16, 32, 32, 32]
    latent_dim: 256
    activation: elu
    mask_channel: false    # true: range_mask as a second input channel

eds:
  epochs: 60             # frozen encoders: reading + encoding every frame once ~2 ms CPU per
                         # frame (~16 s for 8000), then ~1-2 s per epoch (175 windows of 32
                         # frames for 5600 train frames): ~2 min
  batch_size: 16         # sequences
  lr: 1.0e-3
  weight_decay: 1.0e-2
  grad_clip: 1.0
  plateau_patience: 3
  plateau_factor: 0.5
  min_lr: 1.0e-5
  seed: 0
  threads: 0
  seq_len: 32            # BPTT window: 3.2 s at 10 Hz (--seq-len overrides)
  samples_per_epoch: 0   # frames per epoch (windows = samples / seq_len); 0 = the train split's
  finetune_encoders: false # false: pretrained encoders frozen, latents cached once
  encode_chunk: 256      # frames per Encode call while caching latents
  depth_noise_copies: 0  # > 0: each train frame's depth encoded that many times with the recording
                         # camera's stereo noise (the dataset's sensors.depth_noise), one copy per
                         # window; validation on one noisy copy. 0 = the clean depth as recorded
  loss:
    # 0 = the paper's pixel-wise MSE (m^2). > 0 adds edge_weight * mean |d(pred) - d(target)|
    # over the grid's x and y neighbour differences (m; perception/eds/training/edge_loss.h),
    # against the smoothed stair edges of plain MSE. ~0.01..0.05 balances the two at ~2 cm errors.
    edge_weight: 0.0
  model:                 # reconstructor: Linear + LayerNorm -> GRUs -> 2 FC
    fusion_dim: 256
    gru_hidden: 256
    gru_layers: 2
    head_hidden: 256
    head_activation: elu
