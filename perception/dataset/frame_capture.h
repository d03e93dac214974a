// One env's sensors and ground truth for the perception dataset: the clean depth image, the LiDAR
// scan through its noise model (range noise and dropped returns are part of the sensor) into the
// filtered range image and mask, the 15-d state and the ground-truth heightmap, written as the
// next frame of an EpisodeBuffer. Depth noise is NOT applied: the dataset stores clean depth and
// the autoencoder / EDS trainers corrupt their inputs themselves (documented in the file).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "envs/heightmap/heightmap_grid.h"
#include "envs/random.h"
#include "envs/sensors/depth_camera.h"
#include "envs/sensors/lidar.h"
#include "envs/sensors/sensor_config.h"
#include "envs/sensors/terrain_grid.h"
#include "envs/terrain/terrain_map.h"
#include "perception/dataset/episode_buffer.h"
#include "perception/dataset/state_features.h"
#include "perception/lidar_projection.h"
#include "perception/sensor_noise.h"

namespace hmloco {

// The layout of the frames these configs produce.
DatasetLayout MakeDatasetLayout(const SensorsConfig& sensors, const HeightmapConfig& heightmap);

// How far the LiDAR locates its returns exactly for the range image (Lidar::Scan's
// located_range): the image clips ranges at its max_range, so a return beyond only needs to
// exist; ten range-noise sigmas more keep a noisy range from falling back under the clip.
double LidarLocatedRange(const SensorsConfig& sensors);

class FrameCapture {
 public:
  // Validates the configs (ConfigError "sensors.*" / "heightmap.*"); `terrain` and `grid` must
  // describe m's terrain and outlive the capture. `seed` seeds the LiDAR noise and scan phase.
  FrameCapture(const mjModel* m, std::shared_ptr<const TerrainGrid> grid,
               const SensorsConfig& sensors, const TerrainMap& terrain,
               const HeightmapConfig& heightmap, uint64_t seed);

  const DatasetLayout& layout() const { return layout_; }

  // Records d (poses up to date) and the base kinematics as frame buffer->frames, then increments
  // it. The first frame of a buffer sets its start pose. No allocation.
  void Capture(const mjData* d, const BaseKinematics& base, EpisodeBuffer* buffer);

 private:
  DatasetLayout layout_;
  DepthCamera camera_;
  Lidar lidar_;
  LidarNoiseModel lidar_noise_;
  RangeImageProjector projector_;
  const TerrainMap& terrain_;
  HeightmapGrid grid_;
  HeightmapConfig heightmap_config_;
  Rng rng_;
  double lidar_located_range_;  // m: Lidar::Scan's located_range
  int64_t lidar_frame_ = 0;  // continues the non-repetitive scan pattern across episodes
  Eigen::MatrixXf depth_;    // (depth_rows x depth_cols)
  Eigen::Matrix3Xf points_;  // (3 x points_per_frame) sensor frame
  Eigen::VectorXd heights_;  // (num_points)
};

}  // namespace hmloco
