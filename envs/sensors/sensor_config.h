// Plain configuration structs of the simulated sensors (depth camera, LiDAR), the LiDAR range
// image and the sensor noise models. Filled from YAML by app/; every field has its documented
// default. Each struct is validated by the class that consumes it (Validate* below), which throws
// ConfigError("sensors.<group>.<field>", ...) naming the bad value.
#pragma once

#include <string>
#include <vector>

#include "envs/env_config.h"

namespace hmloco {

// A sensor's mount: a site or a camera of the model, plus an optional fixed offset expressed in
// the mount frame (applied as T_world_sensor = T_world_mount * T_offset).
struct SensorMountConfig {
  std::string kind = "site";                         // site | camera
  std::string name;                                  // MJCF site or camera name
  std::vector<double> pos_offset = {0.0, 0.0, 0.0};  // m, in the mount frame
  std::vector<double> rpy_offset = {0.0, 0.0, 0.0};  // rad, roll-pitch-yaw (x, y, z extrinsic)
};

// Geoms of the robot the rays can hit: the robot's geoms (body != world) whose group is listed,
// visible as mj_ray sees them (rgba alpha > 0). Geoms of the mount body that contain the sensor
// origin, or pass within housing_clearance of it, are the housing the sensor sits in and are
// never hit (on the G1 the LiDAR sits inside the head sphere, 6 mm above the neck capsule).
struct SensorRayConfig {
  std::vector<int> robot_geom_groups = {1};  // 1 = robot visual geoms (assets/g1/g1.xml)
  std::string terrain_geom = "terrain";      // plane or heightfield geom of the scene
  double housing_clearance = 0.02;           // m
};

// A D435-like depth camera. The mount frame follows MuJoCo's camera convention: it looks along
// -z, +y is image up, +x image right (a <camera> and a <site> with the same pose are equivalent).
struct DepthCameraConfig {
  SensorMountConfig mount = {"site", "depth_camera", {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  SensorRayConfig rays;
  int width = 160;         // px
  int height = 120;        // px
  double hfov_deg = 75.0;  // D435 depth in 640x480 mode: ~75 x 62 deg
  double vfov_deg = 62.0;
  double min_range = 0.1;  // m along the optical axis; nearer hits read 0 (invalid)
  double max_range = 3.0;  // m along the optical axis; farther hits and misses read max_range
};

// A Livox MID-360-like LiDAR. The sensor frame is the mount frame (x forward, z the sensor's
// up; on the G1 the MID-360 is mounted upside down, so its z points down in the world).
struct LidarConfig {
  SensorMountConfig mount = {"site", "lidar", {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  SensorRayConfig rays;
  int points_per_frame = 20000;     // MID-360: 200k points/s at 10 Hz
  double frame_rate = 10.0;         // Hz (frames are indexed by the caller)
  double elevation_min_deg = -7.0;  // vertical FOV in the sensor frame
  double elevation_max_deg = 52.0;
  double blind_zone = 0.1;  // m: nearer returns are dropped
  double max_range = 40.0;  // m: farther returns are dropped (MID-360: 40 m @ 10 %)
  unsigned seed = 0;        // phase of the scan pattern
};

// Spherical projection of a point cloud into a range image (perception/lidar_projection.h).
// Angles are measured in the projection frame (x forward, z up), into which the caller rotates
// the sensor-frame points. The default elevation band is the MID-360's -7..52 deg sensor FOV seen
// through the G1's upside-down mount: -52..7 deg in the z-up frame.
struct RangeImageConfig {
  int width = 276;                   // columns: azimuth, ~1.3 deg each, seam behind the robot
  int height = 40;                   // rows: elevation, row 0 = highest elevation
  double elevation_min_deg = -52.0;  // projection frame
  double elevation_max_deg = 7.0;
  double min_range = 0.2;  // m: ranges clipped to [min_range, max_range]
  double max_range = 3.0;
  bool row_gap_fill = true;      // row-wise linear gap filling + 3x3 median
  int max_row_gap = 4;           // longest gap (pixels) bridged by row filling
  bool nearest_fill = true;      // nearest-neighbour filling + 3x3 median
  int max_nearest_distance = 3;  // pixels (4-neighbour steps); farther pixels stay empty
  // The medians smooth filled pixels only, so measured pixels keep their measured range; false
  // lets them smooth measured pixels too.
  bool median_keeps_measured = true;
  // Value of pixels with no return and nothing filled (no surface within range).
  double empty_value = 3.0;
};

// Depth-image noise (perception/sensor_noise.h), applied in this order: stereo, Gaussian, edge
// dropout, occlusion masks. Invalid pixels read 0.
struct DepthNoiseConfig {
  double gaussian_std = 0.01;         // m, per pixel
  bool stereo = true;                 // RMS_z = z^2 * subpixel / (f * baseline)
  double stereo_baseline = 0.05;      // m (D435: 50 mm)
  double stereo_subpixel = 0.08;      // px
  int native_width = 640;             // px, native resolution the subpixel figure refers to
  double native_hfov_deg = 75.0;      // f = (native_width / 2) / tan(hfov / 2)
  double occlusion_max_share = 0.03;  // each image: share ~ U(0, max) of pixels masked to 0
  int occlusion_max_blobs = 4;        // random ellipses making up the mask
  double edge_threshold = 0.05;       // m: depth jump to a 4-neighbour that makes an edge pixel
  double edge_dropout_prob = 0.2;     // probability an edge pixel reads 0
  // The eds heightmap source corrupts the depth frames it feeds the EDS with this noise (the
  // closed loop on a stereo camera). Datasets always store clean depth; train-eds adds the same
  // noise to its training frames with eds.depth_noise_copies.
  bool closed_loop = false;
};

// LiDAR point noise (perception/sensor_noise.h): range noise along each point's ray, then
// dropped returns; points pushed inside the blind zone are dropped too.
struct LidarNoiseConfig {
  double range_std = 0.02;     // m (MID-360 range precision <= 2 cm)
  double dropout_prob = 0.01;  // probability a return is lost
  double blind_zone = 0.1;     // m
};

struct SensorsConfig {
  DepthCameraConfig depth;
  LidarConfig lidar;
  RangeImageConfig range_image;
  DepthNoiseConfig depth_noise;
  LidarNoiseConfig lidar_noise;
};

// Each throws ConfigError("<prefix>.<field>", ...); prefixes default to the SensorsConfig paths.
void ValidateMountConfig(const SensorMountConfig& config, const std::string& prefix);
void ValidateRayConfig(const SensorRayConfig& config, const std::string& prefix);
void ValidateDepthCameraConfig(const DepthCameraConfig& config,
                               const std::string& prefix = "sensors.depth");
void ValidateLidarConfig(const LidarConfig& config, const std::string& prefix = "sensors.lidar");
void ValidateRangeImageConfig(const RangeImageConfig& config,
                              const std::string& prefix = "sensors.range_image");
void ValidateDepthNoiseConfig(const DepthNoiseConfig& config,
                              const std::string& prefix = "sensors.depth_noise");
void ValidateLidarNoiseConfig(const LidarNoiseConfig& config,
                              const std::string& prefix = "sensors.lidar_noise");

}  // namespace hmloco
