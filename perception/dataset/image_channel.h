// One image a frame sensor writes every frame (a depth image, a LiDAR range image, its mask). The
// name is the image's dataset in the perception file (dataset_format.h) and the key consumers
// look it up by (DatasetLayout::Image, SequenceBatch::Image), so a new sensor's images travel
// through capture, file and reader without any of them naming it.
#pragma once

#include <string>

namespace hmloco {

// How the file stores the pixels; in memory every image is float (0 / 1 for a mask).
enum class PixelType { kFloat32, kUint8 };

struct ImageChannel {
  std::string name;
  int rows = 0, cols = 0;
  PixelType type = PixelType::kFloat32;
  int size() const { return rows * cols; }
  bool operator==(const ImageChannel& o) const {
    return name == o.name && rows == o.rows && cols == o.cols && type == o.type;
  }
  bool operator!=(const ImageChannel& o) const { return !(*this == o); }
};

// The built-in sensors' images (perception/sensors/): files written before images were named
// hold exactly these three.
inline constexpr const char* kDepthImage = "depth";           // metres along the optical axis
inline constexpr const char* kRangeImage = "range";           // LiDAR range image, metres
inline constexpr const char* kRangeMaskImage = "range_mask";  // 1 = measured, 0 = filled / empty

}  // namespace hmloco
