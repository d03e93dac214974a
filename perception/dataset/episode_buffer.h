// One episode (a fixed-length sequence of frames) of the perception dataset, assembled in memory
// per env and written to the file whole, so an episode cut short (a policy-driven robot fell, or
// the run was interrupted) never reaches the file. Frame arrays are row-major, frame-major, as
// the HDF5 datasets store them.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "envs/heightmap/grid_shape.h"

namespace hmloco {

// Sizes of one frame's arrays.
struct DatasetLayout {
  int depth_rows = 120, depth_cols = 160;  // depth image
  int range_rows = 40, range_cols = 276;   // LiDAR range image and mask
  GridShape grid;                          // heightmap grid (index iy * nx + ix), the env's
  int depth_size() const { return depth_rows * depth_cols; }
  int range_size() const { return range_rows * range_cols; }
  int grid_size() const { return grid.num_points(); }
};

struct EpisodeBuffer {
  void Allocate(const DatasetLayout& layout, int capacity);
  void Clear() { frames = 0; }
  bool full() const { return frames == capacity; }

  DatasetLayout layout;
  int capacity = 0;  // frames
  int frames = 0;    // frames recorded so far
  // Pose of the first frame: the origin of the relative position and yaw of the state.
  Eigen::Vector3d start_pos = Eigen::Vector3d::Zero();
  double start_yaw = 0.0;
  std::vector<float> depth;      // (capacity x depth_rows x depth_cols) metres
  std::vector<float> range;      // (capacity x range_rows x range_cols) metres
  std::vector<uint8_t> mask;     // (capacity x range_rows x range_cols) 1 = measured
  std::vector<float> state;      // (capacity x 15) see state_features.h
  std::vector<float> heightmap;  // (capacity x grid.ny x grid.nx) metres
  std::vector<int32_t> terrain;  // (capacity x 2) terrain type (column) and level
};

inline void EpisodeBuffer::Allocate(const DatasetLayout& l, int cap) {
  layout = l;
  capacity = cap;
  frames = 0;
  depth.assign(static_cast<size_t>(cap) * l.depth_size(), 0.0f);
  range.assign(static_cast<size_t>(cap) * l.range_size(), 0.0f);
  mask.assign(static_cast<size_t>(cap) * l.range_size(), 0);
  state.assign(static_cast<size_t>(cap) * 15, 0.0f);
  heightmap.assign(static_cast<size_t>(cap) * l.grid_size(), 0.0f);
  terrain.assign(static_cast<size_t>(cap) * 2, 0);
}

}  // namespace hmloco
