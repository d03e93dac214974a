// One episode (a fixed-length sequence of frames) of the perception dataset, assembled in memory
// per env and written to the file whole, so an episode cut short (a policy-driven robot fell, or
// the run was interrupted) never reaches the file. Frame arrays are row-major, frame-major, as
// the HDF5 datasets store them.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "envs/heightmap/grid_shape.h"
#include "perception/dataset/image_channel.h"
#include "perception/dataset/state_features.h"

namespace hmloco {

// Sizes of one frame's arrays: the sensors' images, in the order the sensors are built
// (perception/sensors/frame_sensor.h), and the heightmap grid.
struct DatasetLayout {
  std::vector<ImageChannel> images;
  GridShape grid;  // heightmap grid (index iy * nx + ix), the env's
  int grid_size() const { return grid.num_points(); }
  // Position of image `name` in `images`, -1 if no sensor writes it.
  int ImageIndex(const std::string& name) const {
    for (size_t i = 0; i < images.size(); ++i) {
      if (images[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }
  // Throws std::runtime_error naming the image and the ones the layout has.
  const ImageChannel& Image(const std::string& name) const {
    const int i = ImageIndex(name);
    if (i >= 0) return images[i];
    std::string known;
    for (const ImageChannel& c : images) known += (known.empty() ? "" : ", ") + c.name;
    throw std::runtime_error("no image '" + name + "' in this layout (it has: " + known + ")");
  }
};

struct EpisodeBuffer {
  void Allocate(const DatasetLayout& layout, int capacity);
  void Clear() { frames = 0; }
  bool full() const { return frames == capacity; }
  // Frame k of image i (row-major, layout.images[i].size() floats).
  float* image_frame(int i, int k) {
    return images[i].data() + static_cast<size_t>(k) * layout.images[i].size();
  }
  const float* image_frame(int i, int k) const {
    return images[i].data() + static_cast<size_t>(k) * layout.images[i].size();
  }

  // All frames of image `name` (throws std::runtime_error if the layout has none).
  std::vector<float>& image(const std::string& name) {
    layout.Image(name);
    return images[layout.ImageIndex(name)];
  }

  DatasetLayout layout;
  int capacity = 0;  // frames
  int frames = 0;    // frames recorded so far
  // Pose of the first frame: the origin of the relative position and yaw of the state.
  Eigen::Vector3d start_pos = Eigen::Vector3d::Zero();
  double start_yaw = 0.0;
  std::vector<std::vector<float>> images;  // (layout.images) each (capacity x rows x cols)
  std::vector<float> state;                // (capacity x kDatasetStateDim) state_features.h
  std::vector<float> heightmap;            // (capacity x grid.ny x grid.nx) metres
  std::vector<int32_t> terrain;            // (capacity x 2) terrain type (column) and level
};

inline void EpisodeBuffer::Allocate(const DatasetLayout& l, int cap) {
  layout = l;
  capacity = cap;
  frames = 0;
  images.resize(l.images.size());
  for (size_t i = 0; i < l.images.size(); ++i) {
    images[i].assign(static_cast<size_t>(cap) * l.images[i].size(), 0.0f);
  }
  state.assign(static_cast<size_t>(cap) * kDatasetStateDim, 0.0f);
  heightmap.assign(static_cast<size_t>(cap) * l.grid_size(), 0.0f);
  terrain.assign(static_cast<size_t>(cap) * 2, 0);
}

}  // namespace hmloco
