#include "perception/eds/source/sensor_frame_batch.h"

#include <algorithm>

#include "envs/sensors/terrain_grid.h"
#include "envs/terrain/uniform_rng.h"

namespace hmloco::eds {

SensorFrameBatch::SensorFrameBatch(const mjModel* m, const SensorsConfig& sensors,
                                   const TerrainMap& terrain, const HeightmapConfig& heightmap,
                                   int num_envs, uint64_t seed, bool lidar_mask, bool depth_noise)
    : layout_(MakeDatasetLayout(sensors, heightmap)),
      lidar_mask_(lidar_mask),
      depth_noise_on_(depth_noise) {
  ValidateDepthNoiseConfig(sensors.depth_noise);
  const std::string& terrain_name = sensors.depth.rays.terrain_geom;
  const int terrain_geom = mj_name2id(m, mjOBJ_GEOM, terrain_name.c_str());
  if (terrain_geom < 0) {
    throw ConfigError("sensors.depth.rays.terrain_geom", "no geom named '" + terrain_name + "'");
  }
  // One ray-marching grid of the terrain, shared read-only by every env's sensors.
  auto grid = std::make_shared<const TerrainGrid>(m, terrain_geom);
  const DatasetLayout& l = layout_;
  for (int e = 0; e < num_envs; ++e) {
    captures_.push_back(
        std::make_unique<FrameCapture>(m, grid, sensors, terrain, heightmap, seed + e));
    buffers_.emplace_back();
    buffers_.back().Allocate(l, 2);
    depth_noise_.emplace_back(sensors.depth_noise, l.depth_rows, l.depth_cols,
                              sensors.depth.max_range);
    depth_rng_.emplace_back(MixSeed(seed + e, kDepthNoiseStream));
  }
  depth_.setZero(l.depth_size(), num_envs);
  lidar_.setZero((lidar_mask ? 2 : 1) * l.range_size(), num_envs);
  state_.setZero(kDatasetStateDim, num_envs);
}

void SensorFrameBatch::Capture(int env, const mjData* d, const BaseKinematics& base) {
  EpisodeBuffer& buffer = buffers_[env];
  const DatasetLayout& l = layout_;
  if (buffer.frames > 1) buffer.frames = 1;  // keep slot 0 (the start); overwrite slot 1
  const int slot = buffer.frames;
  captures_[env]->Capture(d, base, &buffer);

  // Depth: the buffer's row-major clean image (-> the camera's noise) -> column env (row-major).
  const float* clean = buffer.depth.data() + static_cast<size_t>(slot) * l.depth_size();
  float* depth = depth_.col(env).data();
  std::copy(clean, clean + l.depth_size(), depth);
  if (depth_noise_on_) depth_noise_[env].ApplyRowMajor(depth_rng_[env], depth);

  const size_t range_offset = static_cast<size_t>(slot) * l.range_size();
  float* lidar = lidar_.col(env).data();
  const float* range = buffer.range.data() + range_offset;
  std::copy(range, range + l.range_size(), lidar);
  if (lidar_mask_) {
    const uint8_t* mask = buffer.mask.data() + range_offset;
    float* out = lidar + l.range_size();
    for (int i = 0; i < l.range_size(); ++i) out[i] = static_cast<float>(mask[i]);
  }
  const float* state = buffer.state.data() + static_cast<size_t>(slot) * kDatasetStateDim;
  std::copy(state, state + kDatasetStateDim, state_.col(env).data());
}

}  // namespace hmloco::eds
