// Which dataset images (perception/dataset/image_channel.h) an EDS modality's encoder reads:
// its input channel c is image ModalityImages(name)[c]. A modality reads the first raw_channels
// of its list (the LiDAR's mask channel is optional), so the one table below is all that ties
// the encoders to the sensors; feeding the EDS a new sensor adds its row here.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "perception/dataset/episode_buffer.h"
#include "perception/dataset/image_channel.h"

namespace hmloco::eds {

// Static lists: callers on per-frame paths (eval-eds, the trainers) allocate nothing.
inline const std::vector<std::string>& ModalityImages(const std::string& modality) {
  static const std::vector<std::string> depth = {kDepthImage};
  static const std::vector<std::string> lidar = {kRangeImage, kRangeMaskImage};
  if (modality == "depth") return depth;
  if (modality == "lidar") return lidar;
  throw std::invalid_argument("no EDS modality '" + modality + "' (known: depth, lidar)");
}

// The image a modality's channel 0 reads: its size is the encoder's raw input size.
inline const ImageChannel& ModalityImage(const DatasetLayout& layout, const std::string& modality) {
  return layout.Image(ModalityImages(modality).front());
}

}  // namespace hmloco::eds
