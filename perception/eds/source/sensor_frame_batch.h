// The EDS inputs of E envs at one sensor frame, built by the perception dataset's own FrameCapture
// (perception/dataset/frame_capture.h) so closed-loop inputs are the training inputs: the
// depth image, the LiDAR scan through its noise model into the filtered range image and mask,
// and the 15-d state relative to the episode's first frame (state_features.h). Depth is CLEAN by
// default, as the dataset stores it and stage 2 of the EDS trains on it (its encoders saw
// corrupted images in stage 1 only, and in stage 2 with eds.depth_noise_copies); with depth_noise
// the camera's sensors.depth_noise (DepthNoiseModel: stereo, Gaussian, edge dropout, occlusions)
// is applied to every image, as a D435 would deliver it.
//
// Each env has a two-frame EpisodeBuffer: the first frame after StartEpisode goes to slot 0,
// where Capture takes the episode's start pose from it (exactly as the dataset's first frame of an
// episode), every later frame to slot 1, relative to that start. Capture of distinct envs may run
// on distinct threads; nothing is allocated after construction.
//
// Seeds: env e's FrameCapture gets seed + e (LiDAR scan phase and range noise, as the dataset
// recorder's env e with dataset.seed = seed) and its depth noise Rng(MixSeed(seed + e,
// kDepthNoiseStream)).
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "envs/random.h"
#include "envs/sensors/sensor_config.h"
#include "envs/terrain/terrain_map.h"
#include "perception/dataset/episode_buffer.h"
#include "perception/dataset/frame_capture.h"
#include "perception/dataset/state_features.h"
#include "perception/sensor_noise.h"
#include "policy/nn/tensor.h"

namespace hmloco::eds {

inline constexpr uint64_t kDepthNoiseStream = 0x6564732d64657074ULL;  // "eds-dept"

class SensorFrameBatch {
 public:
  // Validates the sensor configs (ConfigError "sensors.*"); `terrain` must describe m's terrain
  // geom (sensors.depth.rays.terrain_geom) and outlive the batch. lidar_mask: the LiDAR input has
  // the range_mask as a second channel (rows [range_size, 2 range_size)).
  SensorFrameBatch(const mjModel* m, const SensorsConfig& sensors, const TerrainMap& terrain,
                   const HeightmapConfig& heightmap, int num_envs, uint64_t seed, bool lidar_mask,
                   bool depth_noise = false);

  // env's next Capture is the first frame of a new episode (the origin of its state features).
  void StartEpisode(int env) { buffers_[env].frames = 0; }
  // Captures env's frame from d (poses up to date) and its base into column env of depth(),
  // lidar() and state().
  void Capture(int env, const mjData* d, const BaseKinematics& base);

  int num_envs() const { return static_cast<int>(buffers_.size()); }
  const DatasetLayout& layout() const { return layout_; }
  const nn::Matrix& depth() const { return depth_; }  // (depth_rows*depth_cols x E) row-major
  // (range_size x E), or (2*range_size x E) with the mask: range rows then mask rows (0/1).
  const nn::Matrix& lidar() const { return lidar_; }
  const nn::Matrix& state() const { return state_; }  // (15 x E)

 private:
  DatasetLayout layout_;
  int depth_image_ = -1;           // layout_.images index of the depth image
  std::vector<int> lidar_images_;  // layout_.images indices of the LiDAR input's channels
  bool depth_noise_on_ = false;
  std::vector<std::unique_ptr<FrameCapture>> captures_;  // (num_envs)
  std::vector<EpisodeBuffer> buffers_;                   // (num_envs) 2 frames each
  std::vector<DepthNoiseModel> depth_noise_;             // (num_envs)
  std::vector<Rng> depth_rng_;                           // (num_envs)
  nn::Matrix depth_, lidar_, state_;
};

}  // namespace hmloco::eds
