// A simulated depth camera (default: a RealSense D435 in 640x480 mode, rendered at 160 x 120): the
// terrain rasterized (terrain_raster.h: exact depth at every pixel centre) and one ray per pixel
// centre against the robot's own geoms, up to the terrain's depth there. RenderRayMarch gives the
// same image with one grid-marched ray per pixel (the rasterizer's reference).
//
// Image convention: depth(row, col), row 0 = top of the image, col 0 = left; a pinhole with
// fx = (width / 2) / tan(hfov / 2), fy = (height / 2) / tan(vfov / 2). Values are metric depth
// along the optical axis (not ray length). Hits nearer than min_range read 0 (invalid, as the real
// sensor); misses and hits beyond max_range read max_range.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "envs/sensors/ray_caster.h"
#include "envs/sensors/sensor_config.h"
#include "envs/sensors/sensor_mount.h"
#include "envs/sensors/terrain_grid.h"
#include "envs/sensors/terrain_raster.h"

namespace hmloco {

class DepthCamera {
 public:
  // Validates config (ConfigError "sensors.depth.*") and resolves the mount and the geoms.
  DepthCamera(const mjModel* m, std::shared_ptr<const TerrainGrid> terrain,
              const DepthCameraConfig& config);

  int width() const { return config_.width; }
  int height() const { return config_.height; }
  const DepthCameraConfig& config() const { return config_; }
  const SensorMount& mount() const { return mount_; }
  const RayCaster& caster() const { return caster_; }

  // Renders from d's kinematics into *depth, resized to (height x width) if needed (allocation only
  // on the first call). d must belong to the model given at construction.
  void Render(const mjData* d, Eigen::MatrixXf* depth);
  // The same with one ray per pixel marched through the terrain grid (RayCaster::Cast).
  void RenderRayMarch(const mjData* d, Eigen::MatrixXf* depth);
  // The same with mj_ray on the whole scene per pixel (the benchmark's baseline).
  void RenderMjRay(const mjData* d, Eigen::MatrixXf* depth);

  // Unit ray direction of pixel (row, col) in the camera frame (looks along -z, +y up).
  Eigen::Vector3d PixelDirection(int row, int col) const { return dirs_.col(col * height() + row); }

 private:
  enum class Method { kRaster, kRayMarch, kMjRay };
  template <Method kMethod>
  void RenderImpl(const mjData* d, Eigen::MatrixXf* depth);

  DepthCameraConfig config_;
  SensorMount mount_;
  RayCaster caster_;
  double max_half_angle_ = 0.0;  // largest angle between a pixel ray and the optical axis
  Eigen::Matrix3Xd dirs_;        // (3 x width*height) unit pixel rays, camera frame, column-major
  Eigen::VectorXd axial_;        // (width*height) cos(angle to the optical axis) per pixel
  PinholeIntrinsics intrinsics_;
  // Tiles of kTile x kTile pixels: a tile whose cone misses every robot geom's bounding cone
  // casts no robot ray.
  static constexpr int kTile = 8;
  int tiles_x_ = 0, tiles_y_ = 0;
  Eigen::Matrix3Xd tile_dirs_;         // (3 x tiles) unit ray of each tile's centre, camera frame
  Eigen::VectorXd tile_radius_;        // (tiles) largest angle from it to a pixel ray of the tile
  std::vector<uint8_t> tile_robot_;    // (tiles) this frame: a robot geom may be in the tile
  TerrainRasterScratch raster_;
  std::vector<float> terrain_depth_;  // (width*height) column-major axial depth, +inf = none
};

}  // namespace hmloco
