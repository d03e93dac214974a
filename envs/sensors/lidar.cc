#include "envs/sensors/lidar.h"

#include <algorithm>
#include <cmath>

namespace hmloco {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// R2 sequence: alpha = (1/g, 1/g^2) with g the plastic number, the real root of x^3 = x + 1.
constexpr long double kAlpha1 = 1.0L / 1.32471795724474602596L;
constexpr long double kAlpha2 = 1.0L / (1.32471795724474602596L * 1.32471795724474602596L);

double Frac(long double x) { return static_cast<double>(x - std::floor(x)); }

}  // namespace

Lidar::Lidar(const mjModel* m, std::shared_ptr<const TerrainGrid> terrain,
             const LidarConfig& config)
    : config_((ValidateLidarConfig(config), config)),
      mount_(m, config.mount, "sensors.lidar"),
      caster_(m, std::move(terrain), config.rays, mount_.body_id(), mount_.origin_in_body(),
              "sensors.lidar") {
  mjtNum pos[3], mat[9];
  mount_.ReferencePose(m, pos, mat);
  if (mat[8] < 0) projection_from_sensor_ = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  dirs_.resize(3, config_.points_per_frame);
}

void Lidar::PatternDirections(int64_t frame_index, Eigen::Matrix3Xd* dirs) const {
  const int n = config_.points_per_frame;
  if (dirs->cols() != n) dirs->resize(3, n);
  // Start of this frame in the sequence; the seed shifts the start by a large odd stride.
  const uint64_t start = static_cast<uint64_t>(config_.seed) * 0x9E3779B1ULL +
                         static_cast<uint64_t>(frame_index) * static_cast<uint64_t>(n);
  double x = Frac(0.5L + static_cast<long double>(start) * kAlpha1);
  double y = Frac(0.5L + static_cast<long double>(start) * kAlpha2);
  const double a1 = static_cast<double>(kAlpha1), a2 = static_cast<double>(kAlpha2);
  const double el_min = config_.elevation_min_deg * kDegToRad;
  const double el_span = (config_.elevation_max_deg - config_.elevation_min_deg) * kDegToRad;
  for (int k = 0; k < n; ++k) {
    const double az = 2.0 * M_PI * x;
    const double el = el_min + el_span * y;
    const double ce = std::cos(el);
    double* c = dirs->col(k).data();
    c[0] = ce * std::cos(az);
    c[1] = ce * std::sin(az);
    c[2] = std::sin(el);
    x += a1;
    if (x >= 1.0) x -= 1.0;
    y += a2;
    if (y >= 1.0) y -= 1.0;
  }
}

int Lidar::Scan(const mjData* d, int64_t frame_index, Eigen::Matrix3Xf* points,
                double located_range) {
  return ScanImpl<false>(d, frame_index, points, located_range);
}

int Lidar::ScanMjRay(const mjData* d, int64_t frame_index, Eigen::Matrix3Xf* points) {
  return ScanImpl<true>(d, frame_index, points, config_.max_range);
}

template <bool kMjRay>
int Lidar::ScanImpl(const mjData* d, int64_t frame_index, Eigen::Matrix3Xf* points,
                    double located_range) {
  const int n = config_.points_per_frame;
  if (points->cols() != n) points->resize(3, n);
  PatternDirections(frame_index, &dirs_);
  mjtNum pos[3], mat[9];
  mount_.Pose(d, pos, mat);
  // Rays lie at polar angles [90 - el_max, 90 - el_min] deg from the sensor's z axis.
  const mjtNum axis[3] = {mat[2], mat[5], mat[8]};
  caster_.BeginFrame(d, pos, axis, (90.0 - config_.elevation_max_deg) * kDegToRad,
                     (90.0 - config_.elevation_min_deg) * kDegToRad);
  const double blind = config_.blind_zone, max_range = config_.max_range;
  const double walked = std::min(located_range, max_range);
  int count = 0;
  for (int k = 0; k < n; ++k) {
    const double* c = dirs_.col(k).data();
    const mjtNum dir[3] = {mat[0] * c[0] + mat[1] * c[1] + mat[2] * c[2],
                           mat[3] * c[0] + mat[4] * c[1] + mat[5] * c[2],
                           mat[6] * c[0] + mat[7] * c[1] + mat[8] * c[2]};
    double t;
    if (kMjRay) {
      t = caster_.CastMjRay(dir, max_range);
    } else {
      t = caster_.Cast(dir, walked);
      if (t < 0.0 && walked < max_range) {
        const TerrainGrid& terrain = caster_.terrain();
        if (terrain.SurelyHits(pos, dir, max_range)) {
          t = walked;
        } else {  // walk on from where the first walk stopped (the robot lies nearer)
          const mjtNum from[3] = {pos[0] + walked * dir[0], pos[1] + walked * dir[1],
                                  pos[2] + walked * dir[2]};
          const double rest = terrain.Intersect(from, dir, max_range - walked);
          t = rest >= 0.0 ? walked + rest : -1.0;
        }
      }
    }
    if (t < blind) continue;  // miss (-1) or inside the blind zone
    float* p = points->col(count).data();
    p[0] = static_cast<float>(t * c[0]);
    p[1] = static_cast<float>(t * c[1]);
    p[2] = static_cast<float>(t * c[2]);
    ++count;
  }
  return count;
}

}  // namespace hmloco
