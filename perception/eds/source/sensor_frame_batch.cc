#include "perception/eds/source/sensor_frame_batch.h"

#include <algorithm>

#include "envs/sensors/terrain_grid.h"
#include "envs/terrain/uniform_rng.h"
#include "perception/eds/modality_images.h"

namespace hmloco::eds {

SensorFrameBatch::SensorFrameBatch(const mjModel* m, const SensorsConfig& sensors,
                                   const TerrainMap& terrain, const HeightmapConfig& heightmap,
                                   int num_envs, uint64_t seed, bool lidar_mask, bool depth_noise)
    : layout_(MakeDatasetLayout(sensors, heightmap)),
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
  depth_image_ = l.ImageIndex(kDepthImage);
  const std::vector<std::string>& lidar_images = ModalityImages("lidar");  // range, mask
  for (int c = 0; c < (lidar_mask ? 2 : 1); ++c) {
    lidar_images_.push_back(l.ImageIndex(lidar_images[c]));
  }
  for (int e = 0; e < num_envs; ++e) {
    captures_.push_back(
        std::make_unique<FrameCapture>(m, grid, sensors, terrain, heightmap, seed + e));
    buffers_.emplace_back();
    buffers_.back().Allocate(l, 2);
    depth_noise_.emplace_back(sensors.depth_noise, l.images[depth_image_].rows,
                              l.images[depth_image_].cols, sensors.depth.max_range);
    depth_rng_.emplace_back(MixSeed(seed + e, kDepthNoiseStream));
  }
  depth_.setZero(l.images[depth_image_].size(), num_envs);
  lidar_.setZero(static_cast<int>(lidar_images_.size()) * l.images[lidar_images_[0]].size(),
                 num_envs);
  state_.setZero(kDatasetStateDim, num_envs);
}

void SensorFrameBatch::Capture(int env, const mjData* d, const BaseKinematics& base) {
  EpisodeBuffer& buffer = buffers_[env];
  const DatasetLayout& l = layout_;
  if (buffer.frames > 1) buffer.frames = 1;  // keep slot 0 (the start); overwrite slot 1
  const int slot = buffer.frames;
  captures_[env]->Capture(d, base, &buffer);

  // Depth: the buffer's row-major clean image (-> the camera's noise) -> column env (row-major).
  const int depth_size = l.images[depth_image_].size();
  const float* clean = buffer.image_frame(depth_image_, slot);
  float* depth = depth_.col(env).data();
  std::copy(clean, clean + depth_size, depth);
  if (depth_noise_on_) depth_noise_[env].ApplyRowMajor(depth_rng_[env], depth);
  // LiDAR: the range image, then (with the mask channel) its mask.
  float* lidar = lidar_.col(env).data();
  for (int i : lidar_images_) {
    const float* image = buffer.image_frame(i, slot);
    lidar = std::copy(image, image + l.images[i].size(), lidar);
  }
  const float* state = buffer.state.data() + static_cast<size_t>(slot) * kDatasetStateDim;
  std::copy(state, state + kDatasetStateDim, state_.col(env).data());
}

}  // namespace hmloco::eds
