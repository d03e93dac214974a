// A simulated Livox MID-360-like LiDAR by ray casting. Each frame casts points_per_frame rays in
// a deterministic non-repetitive pattern: ray k of frame f is point n = n0(seed) + f * N + k of
// the R2 low-discrepancy sequence (Roberts' plastic-number sequence), mapped to azimuth uniform in
// [0, 360) deg and elevation uniform in [elevation_min, elevation_max] deg of the sensor frame.
// Consecutive frames continue the sequence, so every frame is itself evenly spread, frames differ,
// and the pattern never repeats; the same (seed, frame index) gives the same rays.
//
// Output: the returns as points in the sensor frame (x forward, z the sensor's up), 3 x N float,
// columns [0, count). Returns nearer than blind_zone or beyond max_range (and misses) are dropped.
// Range noise and dropped returns are applied afterwards by perception/sensor_noise.h.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>

#include "envs/sensors/ray_caster.h"
#include "envs/sensors/sensor_config.h"
#include "envs/sensors/sensor_mount.h"
#include "envs/sensors/terrain_grid.h"

namespace hmloco {

class Lidar {
 public:
  // Validates config (ConfigError "sensors.lidar.*") and resolves the mount and the geoms.
  Lidar(const mjModel* m, std::shared_ptr<const TerrainGrid> terrain, const LidarConfig& config);

  const LidarConfig& config() const { return config_; }
  const SensorMount& mount() const { return mount_; }
  const RayCaster& caster() const { return caster_; }
  int points_per_frame() const { return config_.points_per_frame; }

  // Casts frame `frame_index` from d's kinematics. *points is resized to (3 x points_per_frame)
  // if needed (first call only); returns the number of returns written to its first columns.
  // located_range < max_range (m) is for consumers that only need to know a return exists
  // beyond it (a range image clipped nearer): rays are walked up to located_range, and a ray
  // with no hit by then whose hit within max_range is certain (TerrainGrid::SurelyHits) is
  // returned at located_range along its direction instead of being walked on; the others are
  // walked to max_range as usual. The same rays return, in the same order.
  int Scan(const mjData* d, int64_t frame_index, Eigen::Matrix3Xf* points,
           double located_range = std::numeric_limits<double>::infinity());
  // The same with mj_ray on the whole scene per ray (the benchmark's baseline).
  int ScanMjRay(const mjData* d, int64_t frame_index, Eigen::Matrix3Xf* points);

  // Unit ray directions (sensor frame) of frame `frame_index`; *dirs resized to (3 x N) if needed.
  void PatternDirections(int64_t frame_index, Eigen::Matrix3Xd* dirs) const;

  // Rotation taking sensor-frame points into the z-up projection frame of the range image:
  // identity for an upright mount, 180 deg about x (diag(1, -1, -1)) when the sensor's z axis
  // points down at the model's reference pose (the G1's upside-down MID-360). The projection
  // frame keeps the sensor's forward x, so forward lands in the range image's centre.
  const Eigen::Matrix3d& projection_from_sensor() const { return projection_from_sensor_; }

 private:
  template <bool kMjRay>
  int ScanImpl(const mjData* d, int64_t frame_index, Eigen::Matrix3Xf* points,
               double located_range);

  LidarConfig config_;
  SensorMount mount_;
  RayCaster caster_;
  Eigen::Matrix3d projection_from_sensor_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3Xd dirs_;  // (3 x points_per_frame) this frame's rays, sensor frame
};

}  // namespace hmloco
