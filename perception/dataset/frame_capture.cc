#include "perception/dataset/frame_capture.h"

#include <algorithm>

#include "envs/heightmap/heightmap_source.h"

namespace hmloco {

DatasetLayout MakeDatasetLayout(const SensorsConfig& sensors, const HeightmapConfig& heightmap) {
  const HeightmapGrid grid = HeightmapGrid::FromConfig(heightmap);
  DatasetLayout l;
  l.images = FrameSensorImages(sensors);
  l.grid.nx = grid.nx;
  l.grid.ny = grid.ny;
  return l;
}

FrameCapture::FrameCapture(const mjModel* m, std::shared_ptr<const TerrainGrid> grid,
                           const SensorsConfig& sensors, const TerrainMap& terrain,
                           const HeightmapConfig& heightmap, uint64_t seed)
    : layout_(MakeDatasetLayout(sensors, heightmap)),
      terrain_(terrain),
      grid_(HeightmapGrid::FromConfig(heightmap)),
      heightmap_config_(heightmap) {
  const FrameSensorContext context{m, grid, &sensors, seed};
  first_image_.push_back(0);
  for (const auto& [name, entry] : FrameSensorRegistry()) {
    sensors_.push_back(entry.make(context));
    first_image_.push_back(first_image_.back() + static_cast<int>(entry.images(sensors).size()));
  }
  outputs_.resize(layout_.images.size());
  heights_.setZero(grid_.num_points());
}

void FrameCapture::Capture(const mjData* d, const BaseKinematics& base, EpisodeBuffer* buffer) {
  const int k = buffer->frames;
  const DatasetLayout& l = layout_;
  if (k == 0) {
    buffer->start_pos = base.pos_w;
    buffer->start_yaw = YawOf(base.quat_w);
  }
  for (size_t i = 0; i < outputs_.size(); ++i) {
    outputs_[i] = buffer->image_frame(static_cast<int>(i), k);
  }
  for (size_t s = 0; s < sensors_.size(); ++s) sensors_[s]->Capture(d, &outputs_[first_image_[s]]);
  ComputeStateFeatures(base, buffer->start_pos, buffer->start_yaw,
                       buffer->state.data() + static_cast<size_t>(k) * kDatasetStateDim);
  SampleGroundTruthHeightmap(terrain_, grid_, heightmap_config_, base.pos_w, YawOf(base.quat_w),
                             heights_.data());
  float* hm = buffer->heightmap.data() + static_cast<size_t>(k) * l.grid_size();
  for (int i = 0; i < l.grid_size(); ++i) hm[i] = static_cast<float>(heights_[i]);
  // The tile under the base; on the border outside the tile grid, the previous frame's.
  int level = 0, column = 0;
  int32_t* terrain = buffer->terrain.data() + static_cast<size_t>(k) * 2;
  if (terrain_.TileAt(base.pos_w.x(), base.pos_w.y(), &level, &column)) {
    terrain[0] = column;
    terrain[1] = level;
  } else if (k > 0) {
    terrain[0] = terrain[-2];
    terrain[1] = terrain[-1];
  } else {
    terrain[0] = 0;
    terrain[1] = 0;
  }
  ++buffer->frames;
}

}  // namespace hmloco
