#include "perception/dataset/dataset_metadata.h"

#include <algorithm>

#include "perception/dataset/dataset_format.h"
#include "perception/grid_shape_io.h"
#include "policy/nn/hdf5_attributes.h"

namespace hmloco {
namespace {

std::vector<std::string> SplitCommas(const std::string& s) {
  std::vector<std::string> out;
  size_t begin = 0;
  while (begin <= s.size() && !s.empty()) {
    const size_t end = std::min(s.find(',', begin), s.size());
    out.push_back(s.substr(begin, end - begin));
    begin = end + 1;
  }
  return out;
}

}  // namespace

void WriteDatasetMetadata(H5::H5Object& file, const DatasetMetadata& metadata) {
  WriteIntAttribute(file, "sequence_length", metadata.sequence_length);
  WriteDoubleAttribute(file, "frame_rate", metadata.frame_rate);
  WriteStringAttribute(file, "sensors_config", metadata.sensors_config);
  WriteStringAttribute(file, "config", metadata.config);
  WriteStringAttribute(file, "driver", metadata.driver);
  WriteStringAttribute(file, "checkpoint", metadata.checkpoint);
  std::string types;
  for (const std::string& t : metadata.terrain_types) types += (types.empty() ? "" : ",") + t;
  WriteStringAttribute(file, "terrain_types", types);
  WriteIntAttribute(file, "terrain_levels", metadata.terrain_levels);
  WriteIntAttribute(file, "depth_noise_applied", 0);
  WriteIntAttribute(file, "lidar_noise_applied", 1);
  WriteStringAttribute(file, "noise_note",
                       "depth is clean (trainers add depth noise and occlusions themselves); "
                       "the LiDAR's range noise and dropped returns are applied before the "
                       "projection, as part of the sensor");
  WriteStringAttribute(file, "state_fields", kDatasetStateFields);
  std::string images;
  for (const ImageChannel& c : metadata.layout.images) images += (images.empty() ? "" : ",") + c.name;
  WriteStringAttribute(file, "images", images);
  WriteGridShape(file, metadata.layout.grid);
  WriteDoubleAttribute(file, "grid_resolution", metadata.grid_resolution);
  WriteDoubleAttribute(file, "grid_length", metadata.grid_length);
  WriteDoubleAttribute(file, "grid_width", metadata.grid_width);
  WriteDoubleAttribute(file, "grid_offset_x", metadata.grid_offset_x);
  WriteDoubleAttribute(file, "grid_base_offset", metadata.grid_base_offset);
  WriteDoubleAttribute(file, "grid_clip", metadata.grid_clip);
}

DatasetMetadata ReadDatasetMetadata(const H5::H5Object& file, const std::string& path) {
  DatasetMetadata m;
  m.sequence_length = static_cast<int>(ReadIntAttribute(file, "sequence_length", path));
  m.frame_rate = ReadDoubleAttribute(file, "frame_rate", path);
  m.layout.grid = ReadGridShape(file, path);
  // Files written before the images were named hold the built-in sensors' three.
  const std::vector<std::string> images =
      HasAttribute(file, "images")
          ? SplitCommas(ReadStringAttribute(file, "images", path))
          : std::vector<std::string>{kDepthImage, kRangeImage, kRangeMaskImage};
  for (const std::string& name : images) m.layout.images.push_back({name, 0, 0});
  m.grid_resolution = ReadDoubleAttribute(file, "grid_resolution", path);
  m.grid_length = ReadDoubleAttribute(file, "grid_length", path);
  m.grid_width = ReadDoubleAttribute(file, "grid_width", path);
  m.grid_offset_x = ReadDoubleAttribute(file, "grid_offset_x", path);
  m.grid_base_offset = ReadDoubleAttribute(file, "grid_base_offset", path);
  m.grid_clip = ReadDoubleAttribute(file, "grid_clip", path);
  m.sensors_config = ReadStringAttribute(file, "sensors_config", path);
  m.config = ReadStringAttribute(file, "config", path);
  m.driver = ReadStringAttribute(file, "driver", path);
  m.terrain_types = SplitCommas(ReadStringAttribute(file, "terrain_types", path));
  m.terrain_levels = static_cast<int>(ReadIntAttribute(file, "terrain_levels", path));
  m.checkpoint = ReadStringAttribute(file, "checkpoint", path);
  return m;
}

}  // namespace hmloco
