// Settings of the two EDS training stages (configs/perception/eds_train.yaml, read by
// app/config/eds_train_config_loader.h): stage 1 pretrains one modality's convolutional
// autoencoder on corrupted frames (autoencoder_trainer.h), stage 2 trains the recurrent
// reconstructor on sequences (eds_trainer.h). The image sizes, the heightmap grid and the
// normalization come from the dataset, not from here.
#pragma once

#include <cstdint>
#include <string>

#include "perception/eds/eds_config.h"

namespace hmloco::eds {

// Input corruption of stage 1 (docs/design.md: 1 cm Gaussian noise, occlusions up to 3 % of the
// image): Gaussian noise on channel 0 (metres), then 1..max_rects rectangles zeroed (every
// channel) covering together at most max_share of the image.
struct CorruptionConfig {
  double noise_std = 0.01;  // m
  double occlusion_max_share = 0.03;
  int occlusion_max_rects = 3;
  void Validate(const std::string& path) const;  // ConfigError("<path>.<field>")
};

// The epoch loop shared by both stages: AdamW, global gradient clipping, ReduceLrOnPlateau on the
// validation loss (evaluated after every epoch).
struct OptimConfig {
  int epochs = 1;
  int batch_size = 32;  // stage 1: frames; stage 2: sequences
  double lr = 1e-3;
  double weight_decay = 1e-2;  // AdamW, decoupled
  double grad_clip = 1.0;      // max global gradient norm; 0 = none
  int plateau_patience = 2;    // epochs without improvement before the lr drops
  double plateau_factor = 0.5;
  double min_lr = 1e-5;
  unsigned seed = 0;
  int threads = 0;  // OpenMP threads of the convolutions' im2col; 0 = all cores
  void Validate(const std::string& path) const;
};

struct AutoencoderTrainConfig {
  OptimConfig optim{.epochs = 4, .batch_size = 32, .lr = 1e-3, .weight_decay = 1e-4};
  CorruptionConfig corruption;
  // Architecture per modality (raw sizes are taken from the dataset): downsample, input_offset,
  // input_scale, conv_channels, latent_dim, activation. The LiDAR takes the range mask as a
  // second channel when lidar_mask_channel is set.
  ModalityConfig depth = DefaultDepthConfig();
  ModalityConfig lidar = DefaultLidarConfig();
  bool lidar_mask_channel = false;
  // The train split is held in memory (raw frames); above this many frames a seeded subset of
  // whole train episodes is used (0 = no limit).
  int max_train_frames = 20000;
  int max_val_frames = 512;  // evenly spaced frames of the validation split
  int preview_frames = 4;    // rows of the input / reconstruction / |error| PNG
  void Validate(const std::string& path) const;
};

// The stage-2 loss: pixel-wise MSE of the heightmap in metres (the paper) or L1 (pixel: l1),
// plus edge_weight * the edge-aware term of edge_loss.h (L1 on the grid's x and y finite
// differences of prediction vs target, in metres). 0 = the pixel term alone. At ~2 cm errors MSE
// is ~4e-4 m^2 and the difference term ~1e-2 m, so weights around 0.01..0.05 make the two
// comparable (with pixel: l1, ~2e-2 m, weights near 1).
struct EdsLossConfig {
  std::string pixel = "mse";  // mse | l1
  double edge_weight = 0.0;
};

struct EdsTrainConfig {
  OptimConfig optim{
      .epochs = 60, .batch_size = 16, .lr = 1e-3, .weight_decay = 1e-2, .plateau_patience = 3};
  int seq_len = 32;  // BPTT window (3.2 s at 10 Hz)
  // Windows drawn per epoch, in frames (windows = samples / seq_len); 0 = the train split's
  // frame count, so an epoch sees about every frame once.
  int samples_per_epoch = 0;
  // false: the pretrained encoders are frozen, every frame is encoded once and the reconstructor
  // trains on the cached latents; true: the encoders train too (EncoderBackward).
  bool finetune_encoders = false;
  int encode_chunk = 256;  // frames per Encode call when caching latents
  // Stereo depth noise in stage 2 (frozen encoders only): every train frame's depth is encoded
  // this many times, each time with a fresh draw of the recording camera's noise (the dataset's
  // sensors.depth_noise, perception/sensor_noise.h), and each training window reads one copy
  // drawn at random; validation reads one noisy copy. 0 = the clean depth the dataset stores.
  int depth_noise_copies = 0;
  EdsLossConfig loss;
  ReconstructorConfig reconstructor;  // YAML eds.model.*, copied into the model's EdsConfig
  void Validate(const std::string& path) const;
};

}  // namespace hmloco::eds
