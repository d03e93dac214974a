// What a perception dataset file says about itself (dataset_format.h): the frame layout, the
// heightmap grid, the sensors and config it was recorded with, and the terrain. Written by the
// writer and read back by the reader through the one pair of functions below, so each attribute
// is named in one place.
#pragma once

#include <H5Cpp.h>

#include <string>
#include <vector>

#include "perception/dataset/episode_buffer.h"

namespace hmloco {

struct DatasetMetadata {
  DatasetLayout layout;
  int sequence_length = 64;
  double frame_rate = 10.0;
  // Heightmap grid.
  double grid_resolution = 0.0, grid_length = 0.0, grid_width = 0.0, grid_offset_x = 0.0;
  double grid_base_offset = 0.0, grid_clip = 0.0;
  std::string sensors_config;  // JSON
  std::string config;          // resolved YAML
  std::string driver = "scripted_walk";
  std::string checkpoint;
  std::vector<std::string> terrain_types;  // column -> name
  int terrain_levels = 1;
};

// Writes the metadata's root attributes (grid_nx / grid_ny from the layout, `images` the image
// names in layout order; the image sizes and pixel types are the datasets' shapes and types).
void WriteDatasetMetadata(H5::H5Object& file, const DatasetMetadata& metadata);

// Reads them back; the layout's images get their names only (a file without `images` holds the
// built-in three: depth, range, range_mask), their sizes and types are left to the caller (from
// the datasets). Throws std::runtime_error naming `path` and the attribute when one is missing.
DatasetMetadata ReadDatasetMetadata(const H5::H5Object& file, const std::string& path);

}  // namespace hmloco
