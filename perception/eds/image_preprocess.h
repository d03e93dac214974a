// The fixed input transform in front of an encoder: channel 0 normalized as
// (x - input_offset) / input_scale, further channels unchanged, then average pooling by
// `downsample` (ModalityConfig). Applied by EdsModel to raw frames and by the autoencoder
// trainer to build the network's inputs (and reconstruction targets).
#pragma once

#include "perception/eds/eds_config.h"
#include "policy/nn/tensor.h"

namespace hmloco::eds {

// raw (raw_dim x batch) -> *net (net_dim x batch), resized (no allocation for a repeated batch).
void PreprocessImages(const ModalityConfig& config, const nn::Matrix& raw, nn::Matrix* net);

}  // namespace hmloco::eds
