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
}

void DepthCamera::Render(const mjData* d, Eigen::MatrixXf* depth) { RenderImpl<false>(d, depth); }

void DepthCamera::RenderMjRay(const mjData* d, Eigen::MatrixXf* depth) {
  RenderImpl<true>(d, depth);
}

template <bool kMjRay>
void DepthCamera::RenderImpl(const mjData* d, Eigen::MatrixXf* depth) {
  const int w = config_.width, h = config_.height;
  if (depth->rows() != h || depth->cols() != w) depth->resize(h, w);
  mjtNum pos[3], mat[9];
  mount_.Pose(d, pos, mat);
  // Optical axis = -z of the camera frame (third column of mat, negated).
  const mjtNum axis[3] = {-mat[2], -mat[5], -mat[8]};
  caster_.BeginFrame(d, pos, axis, 0.0, max_half_angle_ + 1e-6);
  float* out = depth->data();  // column-major, matches dirs_ order
  const double min_range = config_.min_range, max_range = config_.max_range;
  for (Eigen::Index k = 0; k < dirs_.cols(); ++k) {
    const double* c = dirs_.col(k).data();
    const mjtNum dir[3] = {mat[0] * c[0] + mat[1] * c[1] + mat[2] * c[2],
                           mat[3] * c[0] + mat[4] * c[1] + mat[5] * c[2],
                           mat[6] * c[0] + mat[7] * c[1] + mat[8] * c[2]};
    const double max_dist = max_range / axial_[k];
    const double t = kMjRay ? caster_.CastMjRay(dir, max_dist) : caster_.Cast(dir, max_dist);
    double z = t < 0 ? max_range : t * axial_[k];
    if (z < min_range) z = 0.0;
    out[k] = static_cast<float>(std::min(z, max_range));
  }
}

}  // namespace hmloco
