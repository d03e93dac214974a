#include "envs/sensors/depth_camera.h"

#include <algorithm>
#include <cmath>

namespace hmloco {
namespace {
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

DepthCamera::DepthCamera(const mjModel* m, std::shared_ptr<const TerrainGrid> terrain,
                         const DepthCameraConfig& config)
    : config_((ValidateDepthCameraConfig(config), config)),
      mount_(m, config.mount, "sensors.depth"),
      caster_(m, std::move(terrain), config.rays, mount_.body_id(), mount_.origin_in_body(),
              "sensors.depth") {
  const int w = config_.width, h = config_.height;
  const double fx = 0.5 * w / std::tan(0.5 * config_.hfov_deg * kDegToRad);
  const double fy = 0.5 * h / std::tan(0.5 * config_.vfov_deg * kDegToRad);
  intrinsics_ = {w, h, fx, fy};
  terrain_depth_.resize(static_cast<size_t>(w) * h);
  tiles_x_ = (w + kTile - 1) / kTile;
  tiles_y_ = (h + kTile - 1) / kTile;
  dirs_.resize(3, static_cast<Eigen::Index>(w) * h);
  axial_.resize(static_cast<Eigen::Index>(w) * h);
  for (int col = 0; col < w; ++col) {
    for (int row = 0; row < h; ++row) {
      const Eigen::Vector3d ray((col + 0.5 - 0.5 * w) / fx, -(row + 0.5 - 0.5 * h) / fy, -1.0);
      const Eigen::Index k = static_cast<Eigen::Index>(col) * h + row;
      dirs_.col(k) = ray.normalized();
      axial_[k] = 1.0 / ray.norm();
      max_half_angle_ = std::max(max_half_angle_, std::acos(axial_[k]));
    }
  }
  tile_dirs_.resize(3, tiles_x_ * tiles_y_);
  tile_radius_.setZero(tiles_x_ * tiles_y_);
  tile_robot_.assign(tiles_x_ * tiles_y_, 0);
  for (int tx = 0; tx < tiles_x_; ++tx) {
    for (int ty = 0; ty < tiles_y_; ++ty) {
      const int t = tx * tiles_y_ + ty;
      const int c0 = tx * kTile, c1 = std::min(w, c0 + kTile) - 1;
      const int r0 = ty * kTile, r1 = std::min(h, r0 + kTile) - 1;
      const Eigen::Vector3d centre = (dirs_.col(static_cast<Eigen::Index>(c0) * h + r0) +
                                      dirs_.col(static_cast<Eigen::Index>(c1) * h + r1))
                                         .normalized();
      tile_dirs_.col(t) = centre;
      for (int col = c0; col <= c1; ++col) {
        for (int row = r0; row <= r1; ++row) {
          const double cosine = std::clamp(
              centre.dot(dirs_.col(static_cast<Eigen::Index>(col) * h + row)), -1.0, 1.0);
          tile_radius_[t] = std::max(tile_radius_[t], std::acos(cosine) + 1e-9);
        }
      }
    }
  }
}

void DepthCamera::Render(const mjData* d, Eigen::MatrixXf* depth) {
  RenderImpl<Method::kRaster>(d, depth);
}

void DepthCamera::RenderRayMarch(const mjData* d, Eigen::MatrixXf* depth) {
  RenderImpl<Method::kRayMarch>(d, depth);
}

void DepthCamera::RenderMjRay(const mjData* d, Eigen::MatrixXf* depth) {
  RenderImpl<Method::kMjRay>(d, depth);
}

template <DepthCamera::Method kMethod>
void DepthCamera::RenderImpl(const mjData* d, Eigen::MatrixXf* depth) {
  const int w = config_.width, h = config_.height;
  if (depth->rows() != h || depth->cols() != w) depth->resize(h, w);
  mjtNum pos[3], mat[9];
  mount_.Pose(d, pos, mat);
  // Optical axis = -z of the camera frame (third column of mat, negated).
  const mjtNum axis[3] = {-mat[2], -mat[5], -mat[8]};
  caster_.BeginFrame(d, pos, axis, 0.0, max_half_angle_ + 1e-6);
  const double min_range = config_.min_range, max_range = config_.max_range;
  float* out = depth->data();  // column-major, matches dirs_ order
  // Axial depth of the nearest hit (misses read max_range) -> the sensor's reading.
  const auto reading = [&](double z) {
    return static_cast<float>(z < min_range ? 0.0 : std::min(z, max_range));
  };
  // A camera-frame direction c in the world.
  const auto to_world = [&](const double* c, mjtNum dir[3]) {
    for (int i = 0; i < 3; ++i) {
      dir[i] = mat[3 * i] * c[0] + mat[3 * i + 1] * c[1] + mat[3 * i + 2] * c[2];
    }
  };
  if constexpr (kMethod == Method::kRaster) {
    RenderTerrainDepth(caster_.terrain(), pos, mat, intrinsics_, max_range, &raster_,
                       terrain_depth_.data());
    for (Eigen::Index t = 0; t < tile_dirs_.cols(); ++t) {
      mjtNum dir[3];
      to_world(tile_dirs_.col(t).data(), dir);
      tile_robot_[t] = caster_.RobotNear(dir, tile_radius_[t]);
    }
    for (int col = 0; col < w; ++col) {
      const uint8_t* tiles = tile_robot_.data() + static_cast<size_t>(col / kTile) * tiles_y_;
      for (int row = 0; row < h; ++row) {
        const Eigen::Index k = static_cast<Eigen::Index>(col) * h + row;
        const double terrain_z = terrain_depth_[k];  // +inf: no terrain within max_range
        double z = std::isinf(terrain_z) ? max_range : terrain_z;
        if (tiles[row / kTile]) {  // robot geoms in front of the terrain
          mjtNum dir[3];
          to_world(dirs_.col(k).data(), dir);
          const double t = caster_.CastRobot(dir, z / axial_[k]);
          if (t >= 0) z = t * axial_[k];
        }
        out[k] = reading(z);
      }
    }
    return;
  }
  for (Eigen::Index k = 0; k < dirs_.cols(); ++k) {
    mjtNum dir[3];
    to_world(dirs_.col(k).data(), dir);
    const double max_dist = max_range / axial_[k];
    const double t = kMethod == Method::kMjRay ? caster_.CastMjRay(dir, max_dist)
                                               : caster_.Cast(dir, max_dist);
    out[k] = reading(t >= 0 ? t * axial_[k] : max_range);
  }
}

}  // namespace hmloco
