// One env's sensors and ground truth for the perception dataset: every registered frame sensor's
// images (perception/sensors/frame_sensor.h: the clean depth image; the LiDAR scan through its
// noise model into the filtered range image and mask), the 15-d state and the ground-truth
// heightmap, written as the next frame of an EpisodeBuffer. Depth noise is NOT applied: the
// dataset stores clean depth and the autoencoder / EDS trainers corrupt their inputs themselves
// (documented in the file).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "envs/heightmap/heightmap_grid.h"
#include "envs/sensors/sensor_config.h"
#include "envs/sensors/terrain_grid.h"
#include "envs/terrain/terrain_map.h"
#include "perception/dataset/episode_buffer.h"
#include "perception/dataset/state_features.h"
#include "perception/sensors/frame_sensor.h"

namespace hmloco {

// The layout of the frames these configs produce: every registered sensor's images and the grid.
DatasetLayout MakeDatasetLayout(const SensorsConfig& sensors, const HeightmapConfig& heightmap);

class FrameCapture {
 public:
  // Builds every registered sensor (each validates its config: ConfigError "sensors.*") and
  // validates the heightmap config; `terrain` and `grid` must describe m's terrain and outlive
  // the capture. `seed` seeds the sensors' noise and scan phase.
  FrameCapture(const mjModel* m, std::shared_ptr<const TerrainGrid> grid,
               const SensorsConfig& sensors, const TerrainMap& terrain,
               const HeightmapConfig& heightmap, uint64_t seed);

  const DatasetLayout& layout() const { return layout_; }

  // Records d (poses up to date) and the base kinematics as frame buffer->frames, then increments
  // it. The first frame of a buffer sets its start pose. No allocation.
  void Capture(const mjData* d, const BaseKinematics& base, EpisodeBuffer* buffer);

 private:
  DatasetLayout layout_;
  std::vector<std::unique_ptr<FrameSensor>> sensors_;  // registry order
  std::vector<int> first_image_;  // (sensors_ + 1) each sensor's first image in layout_.images
  std::vector<float*> outputs_;   // (layout_.images) this frame's image pointers
  const TerrainMap& terrain_;
  HeightmapGrid grid_;
  HeightmapConfig heightmap_config_;
  Eigen::VectorXd heights_;  // (num_points)
};

}  // namespace hmloco
