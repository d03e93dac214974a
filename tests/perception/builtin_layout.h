// The built-in sensors' frame layout (depth, range, range_mask) at the small sizes tests write by
// hand.
#pragma once

#include "perception/dataset/episode_buffer.h"

namespace hmloco {

inline DatasetLayout BuiltinLayout(int depth_rows, int depth_cols, int range_rows, int range_cols,
                                   int grid_nx, int grid_ny) {
  DatasetLayout l;
  l.images = {{kDepthImage, depth_rows, depth_cols, PixelType::kFloat32},
              {kRangeImage, range_rows, range_cols, PixelType::kFloat32},
              {kRangeMaskImage, range_rows, range_cols, PixelType::kUint8}};
  l.grid.nx = grid_nx;
  l.grid.ny = grid_ny;
  return l;
}

}  // namespace hmloco
