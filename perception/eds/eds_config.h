// Architecture and normalization of the EDS (docs/design.md, Perception): per-modality CNN encoders
// (4 stride-2 3x3 convolutions -> flatten -> FC -> latent), and the recurrent reconstructor
// (latents + robot state + previous heightmap -> Linear + LayerNorm -> stacked GRU -> 2 FC ->
// heightmap). Everything a model file needs to be rebuilt is here and is written as HDF5
// attributes next to the weights (eds_io.h).
//
// Image inputs are the dataset's frames flattened row-major per channel: a (C*H*W x batch)
// matrix, index c*H*W + y*W + x (policy/nn/im2col.h). Depth: 1 x 120 x 160 metric depth (m).
// LiDAR: the 40 x 276 range image (m), and with lidar_mask_channel the range_mask (0/1) as a
// second channel, rows [11040, 22080).
#pragma once

#include <string>
#include <vector>

#include "envs/heightmap/grid_shape.h"

namespace hmloco::eds {

// One image modality's encoder (and its autoencoder's decoder).
struct ModalityConfig {
  std::string name;      // "depth" | "lidar"
  int raw_channels = 1;  // channels of the input as given (lidar: 2 with the mask)
  int raw_height = 1;
  int raw_width = 1;
  // Average pooling factor applied before the encoder (depth downscaling); 1 = none. Must
  // divide raw_height and raw_width.
  int downsample = 1;
  bool circular_width = false;  // LiDAR: the azimuth wraps
  // Channel 0 enters the network as (x - input_offset) / input_scale; further channels (the
  // mask) enter as they are.
  double input_offset = 0.0;
  double input_scale = 1.0;
  // The 4 stride-2 convolutions. 16-32-32-32 keeps one fused frame (depth + LiDAR encoders and
  // the GRU step) at ~1.5 ms on one thread; 16-32-64-64 took ~2.1 ms.
  std::vector<int> conv_channels = {16, 32, 32, 32};
  int latent_dim = 256;
  std::string activation = "elu";  // policy/nn/activation.h names

  int height() const { return raw_height / downsample; }  // network input size
  int width() const { return raw_width / downsample; }
  int raw_dim() const { return raw_channels * raw_height * raw_width; }
  int net_dim() const { return raw_channels * height() * width(); }
  // Size after the i-th convolution (i = 0 is the input): floor((s + 2 - 3) / 2) + 1.
  int height_at(int i) const;
  int width_at(int i) const;
  // Throws ConfigError("<path>.<field>", ...) naming the bad value.
  void Validate(const std::string& path) const;
  bool operator==(const ModalityConfig& other) const = default;
};

// 1 x 120 x 160 depth in metres (0..max range), normalized around 1.5 m.
ModalityConfig DefaultDepthConfig();
// 40 x 276 range image in metres (0.2..3.0), circular along the width; 2 channels with the mask.
ModalityConfig DefaultLidarConfig(bool with_mask = false);

// The recurrent reconstructor behind the encoders (YAML eds.model.*, stored in the model file):
// fusion Linear + LayerNorm, stacked GRUs, a 2-layer head.
struct ReconstructorConfig {
  int fusion_dim = 256;  // Linear + LayerNorm width
  int gru_hidden = 256;
  int gru_layers = 2;
  int head_hidden = 256;  // the first of the 2 FC layers
  std::string head_activation = "elu";
  void Validate(const std::string& path) const;  // ConfigError("<path>.<field>")
};

struct EdsConfig {
  bool use_depth = true;
  bool use_lidar = true;
  ModalityConfig depth = DefaultDepthConfig();
  ModalityConfig lidar = DefaultLidarConfig();
  int state_dim = 15;
  // State normalization (x - mean) / std, per feature; empty = 0 / 1.
  std::vector<double> state_mean;
  std::vector<double> state_std;
  GridShape grid;  // the heightmap grid it predicts (the dataset's, the env's)
  // The network predicts (h - height_offset) / height_scale; outputs are in metres.
  double height_offset = 0.0;
  double height_scale = 1.0;
  ReconstructorConfig reconstructor;

  int num_points() const { return grid.num_points(); }
  int latent_total() const;  // sum of the used modalities' latent_dim
  int fusion_input_dim() const { return latent_total() + state_dim + num_points(); }
  // Throws ConfigError("eds.<field>", ...).
  void Validate() const;
};

}  // namespace hmloco::eds
