#include "perception/lidar_projection.h"

#include <algorithm>
#include <cmath>

namespace hmloco {
namespace {
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

RangeImageProjector::RangeImageProjector(const RangeImageConfig& config)
    : config_((ValidateRangeImageConfig(config), config)) {
  el_min_ = config_.elevation_min_deg * kDegToRad;
  el_max_ = config_.elevation_max_deg * kDegToRad;
  range_.resize(config_.height, config_.width);
  scratch_.resize(config_.height, config_.width);
  mask_.resize(config_.height, config_.width);
  has_value_.resize(config_.height, config_.width);
  nearest_.Resize(config_.height, config_.width);
}

bool RangeImageProjector::PixelOf(double x, double y, double z, int* row, int* col) const {
  const double horizontal = std::sqrt(x * x + y * y);
  const double el = std::atan2(z, horizontal);
  const double v = (el_max_ - el) / (el_max_ - el_min_) * config_.height;
  if (!(v >= 0.0 && v < config_.height)) return false;
  const double az = std::atan2(y, x);
  const double u = (M_PI - az) / (2.0 * M_PI) * config_.width;
  int c = static_cast<int>(std::floor(u));
  if (c >= config_.width) c -= config_.width;
  if (c < 0) c += config_.width;
  *row = static_cast<int>(v);
  *col = c;
  return true;
}

double RangeImageProjector::ColumnAzimuthDeg(int col) const {
  return 180.0 - (col + 0.5) * 360.0 / config_.width;
}

double RangeImageProjector::RowElevationDeg(int row) const {
  return config_.elevation_max_deg -
         (row + 0.5) * (config_.elevation_max_deg - config_.elevation_min_deg) / config_.height;
}

void RangeImageProjector::Project(const Eigen::Ref<const Eigen::Matrix3Xf>& points, int count,
                                  const Eigen::Matrix3d& projection_from_sensor) {
  const float min_range = static_cast<float>(config_.min_range);
  const float max_range = static_cast<float>(config_.max_range);
  mask_.setZero();
  range_.setZero();
  const Eigen::Matrix3d& rot = projection_from_sensor;
  count = std::min<int>(count, static_cast<int>(points.cols()));
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d p = rot * points.col(k).cast<double>();
    const double r = p.norm();
    if (!(r > 0.0) || !std::isfinite(r)) continue;
    int row, col;
    if (!PixelOf(p.x(), p.y(), p.z(), &row, &col)) continue;
    const float value = std::clamp(static_cast<float>(r), min_range, max_range);
    if (!mask_(row, col) || value < range_(row, col)) {
      range_(row, col) = value;
      mask_(row, col) = 1;
    }
  }
  has_value_ = mask_;
  const ByteImage* keep = config_.median_keeps_measured ? &mask_ : nullptr;
  if (config_.row_gap_fill) {
    FillRowGaps(config_.max_row_gap, true, &range_, &has_value_);
    Median3x3(range_, has_value_, keep, true, &scratch_);
    range_.swap(scratch_);
  }
  if (config_.nearest_fill) {
    nearest_.Apply(config_.max_nearest_distance, true, &range_, &has_value_);
    Median3x3(range_, has_value_, keep, true, &scratch_);
    range_.swap(scratch_);
  }
  const float empty = static_cast<float>(config_.empty_value);
  for (Eigen::Index k = 0; k < range_.size(); ++k) {
    if (!has_value_.data()[k]) range_.data()[k] = empty;
  }
}

double LidarLocatedRange(const SensorsConfig& sensors) {
  return sensors.range_image.max_range + std::max(0.1, 10.0 * sensors.lidar_noise.range_std);
}

}  // namespace hmloco
