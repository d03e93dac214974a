// Per-frame cost of the simulated sensors on a curriculum heightfield with the G1 model: depth
// camera and LiDAR by the terrain-grid ray caster and by plain mj_ray (the baseline, same run),
// the range-image projection with filtering, and the noise models. For `hmloco bench sensors`.
// Lives in perception/ because it times the projection, which envs/ cannot depend on.
#pragma once

#include <string>

#include "envs/env_config.h"
#include "envs/sensors/sensor_config.h"

namespace hmloco {

struct SensorBenchmarkOptions {
  TerrainConfig terrain;  // default: the full curriculum grid (10 levels x 7 types, 8 m tiles)
  RobotConfig robot;      // default: assets/g1/g1.xml
  SensorsConfig sensors;
  int frames = 10;  // frames per placement for the fast path (and projection, noise)
  // mj_ray baseline: one frame per placement casting every baseline_stride-th ray, its time
  // scaled to the full frame (mj_ray costs 1-25 s per full frame on the curriculum grid).
  bool baseline = true;
  int baseline_stride = 16;
  int levels = 3;  // placements: this many levels (spread over 0..num_levels-1) x types
  unsigned seed = 0;
};

struct SensorBenchmarkResult {
  double depth_ms = 0.0;         // one depth image: terrain rasterized, robot geoms ray-cast
  double depth_ms_ray_march = 0.0;  // the same image with one grid-marched ray per pixel
  // Largest |rasterized - ray-marched| depth (m) and the pixels differing by more than 1e-4 m
  // (rays grazing a silhouette edge), over every frame of the fast path.
  double max_depth_raster_diff = 0.0;
  int64_t depth_raster_pixels_off = 0;
  int64_t depth_pixels = 0;
  double lidar_ms = 0.0;         // one LiDAR frame (points_per_frame rays), grid ray caster
  // The same frame located only up to LidarLocatedRange (as the dataset and the eds source scan
  // it), and the range-image pixels (range or mask) that differ from the full frame's after the
  // same noise, over every frame of the fast path.
  double lidar_ms_located = 0.0;
  int64_t lidar_located_pixels_off = 0;
  double projection_ms = 0.0;    // projection + gap/nearest filling + medians of one frame
  double depth_noise_ms = 0.0;   // DepthNoiseModel::Apply on one image
  double lidar_noise_ms = 0.0;   // LidarNoiseModel::Apply on one frame
  double depth_ms_mj_ray = 0.0;  // the same depth image by mj_ray per pixel
  double lidar_ms_mj_ray = 0.0;  // the same LiDAR frame by mj_ray per ray
  // Largest |grid walk - mj_ray| ray length (m) over the baseline's rays that mj_ray ends on the
  // terrain (1e9 if the grid walk missed one of them).
  double max_depth_diff = 0.0;
  double max_lidar_diff = 0.0;
  double lidar_points = 0.0;  // mean returns per frame
  int placements = 0;
  int terrain_rows = 0, terrain_cols = 0;  // heightfield size
};

// Builds the scene, places the robot on `levels` x types tile edges (facing the tile's features)
// and times each sensor there; averages over all placements. Throws ConfigError on bad config.
SensorBenchmarkResult RunSensorBenchmark(const SensorBenchmarkOptions& options);

}  // namespace hmloco
