// Stage-1 input corruption (docs/design.md, Perception: the paper pretrains its autoencoders on
// inputs with 1 cm Gaussian noise and random occlusion masks up to 3 % of the image). Applied to
// raw frames in metres, before PreprocessImages, so the noise std is in metres whatever the
// downsampling; the clean frame stays the reconstruction target.
#pragma once

#include <cstdint>
#include <random>

#include "perception/eds/eds_config.h"
#include "perception/eds/training/training_config.h"
#include "policy/nn/tensor.h"

namespace hmloco::eds {

// frames: (raw_dim x N) of `modality` (channel-major, row-major pixels), modified in place:
//   channel 0 += N(0, noise_std), clamped at 0 (0 = no measurement, as in the dataset);
//   then k ~ U{1..occlusion_max_rects} rectangles, together at most a share
//   s ~ U(0, occlusion_max_share) of the H x W image (each rect area <= s*H*W / k, aspect ratio
//   U(0.5, 2)), zeroed in every channel (a LiDAR mask channel then reads "not measured").
// Returns the number of occluded pixels (per channel, overlaps counted once) over all frames.
int64_t CorruptImages(const ModalityConfig& modality, const CorruptionConfig& config,
                      std::mt19937_64& rng, nn::Matrix* frames);

}  // namespace hmloco::eds
