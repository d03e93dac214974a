// A tiny EDS of every part (both encoders, fusion, two GRUs, head) for the EDS tests: 12 x 16
// depth pooled to 6 x 8, an 8 x 20 circular LiDAR with its mask channel, a 4 x 3 grid.
#pragma once

#include "perception/eds/eds_config.h"

namespace hmloco::eds::testing {

inline ModalityConfig TinyDepth() {
  return {.name = "depth",
          .raw_channels = 1,
          .raw_height = 12,
          .raw_width = 16,
          .downsample = 2,
          .input_offset = 1.5,
          .input_scale = 1.5,
          .conv_channels = {2, 3, 4, 4},
          .latent_dim = 6};
}

inline ModalityConfig TinyLidar() {
  return {.name = "lidar",
          .raw_channels = 2,
          .raw_height = 8,
          .raw_width = 20,
          .circular_width = true,
          .input_offset = 1.6,
          .input_scale = 1.4,
          .conv_channels = {2, 3, 3, 4},
          .latent_dim = 5};
}

// State normalization and the height scaling left at their defaults.
inline EdsConfig TinyConfig() {
  EdsConfig c;
  c.depth = TinyDepth();
  c.lidar = TinyLidar();
  c.grid.nx = 4;
  c.grid.ny = 3;
  c.reconstructor.fusion_dim = 8;
  c.reconstructor.gru_hidden = 7;
  c.reconstructor.gru_layers = 2;
  c.reconstructor.head_hidden = 9;
  return c;
}

}  // namespace hmloco::eds::testing
