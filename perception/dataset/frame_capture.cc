#include "perception/dataset/frame_capture.h"

#include <algorithm>

#include "envs/heightmap/heightmap_source.h"

namespace hmloco {

DatasetLayout MakeDatasetLayout(const SensorsConfig& sensors, const HeightmapConfig& heightmap) {
  const HeightmapGrid grid = HeightmapGrid::FromConfig(heightmap);
  DatasetLayout l;
  l.depth_rows = sensors.depth.height;
  l.depth_cols = sensors.depth.width;
  l.range_rows = sensors.range_image.height;
  l.range_cols = sensors.range_image.width;
  l.grid.nx = grid.nx;
  l.grid.ny = grid.ny;
  return l;
}

double LidarLocatedRange(const SensorsConfig& sensors) {
  return sensors.range_image.max_range + std::max(0.1, 10.0 * sensors.lidar_noise.range_std);
}

FrameCapture::FrameCapture(const mjModel* m, std::shared_ptr<const TerrainGrid> grid,
                           const SensorsConfig& sensors, const TerrainMap& terrain,
                           const HeightmapConfig& heightmap, uint64_t seed)
    : layout_(MakeDatasetLayout(sensors, heightmap)),
      camera_(m, grid, sensors.depth),
      lidar_(m, grid, [&] {
        LidarConfig c = sensors.lidar;
        c.seed = sensors.lidar.seed + static_cast<unsigned>(seed);
        return c;
      }()),
      lidar_noise_(sensors.lidar_noise),
      projector_(sensors.range_image),
      terrain_(terrain),
      grid_(HeightmapGrid::FromConfig(heightmap)),
      heightmap_config_(heightmap),
      rng_(seed),
      lidar_located_range_(LidarLocatedRange(sensors)) {
  ValidateLidarNoiseConfig(sensors.lidar_noise);
  depth_.setZero(layout_.depth_rows, layout_.depth_cols);
  points_.setZero(3, lidar_.points_per_frame());
  heights_.setZero(grid_.num_points());
}

void FrameCapture::Capture(const mjData* d, const BaseKinematics& base, EpisodeBuffer* buffer) {
  const int k = buffer->frames;
  const DatasetLayout& l = layout_;
  if (k == 0) {
    buffer->start_pos = base.pos_w;
    buffer->start_yaw = YawOf(base.quat_w);
  }
  camera_.Render(d, &depth_);
  float* depth = buffer->depth.data() + static_cast<size_t>(k) * l.depth_size();
  for (int r = 0; r < l.depth_rows; ++r) {
    for (int c = 0; c < l.depth_cols; ++c) depth[r * l.depth_cols + c] = depth_(r, c);
  }
  const int count = lidar_.Scan(d, lidar_frame_++, &points_, lidar_located_range_);
  const int kept = lidar_noise_.Apply(rng_, &points_, count);
  projector_.Project(points_, kept, lidar_.projection_from_sensor());
  float* range = buffer->range.data() + static_cast<size_t>(k) * l.range_size();
  uint8_t* mask = buffer->mask.data() + static_cast<size_t>(k) * l.range_size();
  for (int r = 0; r < l.range_rows; ++r) {
    for (int c = 0; c < l.range_cols; ++c) {
      range[r * l.range_cols + c] = projector_.range()(r, c);
      mask[r * l.range_cols + c] = projector_.mask()(r, c);
    }
  }
  ComputeStateFeatures(base, buffer->start_pos, buffer->start_yaw,
                       buffer->state.data() + static_cast<size_t>(k) * 15);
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
