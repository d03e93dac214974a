// Spherical projection of a LiDAR point cloud into a range image with the paper's filtering
// (row-wise gap filling and nearest-neighbour filling, each followed by a 3x3 median; ranges
// clipped to [min_range, max_range]) and a mask of the pixels that were measured. Takes any cloud
// in the sensor frame plus the rotation into the projection frame, so a recorded real scan goes
// through the same code as a simulated one.
//
// Conventions (projection frame: x forward, y left, z up):
//   azimuth a = atan2(y, x) in (-180, 180] deg, elevation e = asin(z / range);
//   column = floor((180 - a) / 360 * width) mod width: column 0 starts just left of straight
//     behind (a = +180), the image runs left -> forward -> right, forward (a = 0) lies on the
//     boundary between columns width/2 - 1 and width/2 (the image centre), and the seam is behind;
//   row = floor((e_max - e) / (e_max - e_min) * height): row 0 = highest elevation, points outside
//     [e_min, e_max) are dropped;
//   value = Euclidean range from the sensor origin (m); the nearest point wins a pixel.
// Pixels left empty after filling read empty_value (no surface within range).
#pragma once

#include <Eigen/Core>

#include "envs/sensors/sensor_config.h"
#include "perception/image_filters.h"

namespace hmloco {

class RangeImageProjector {
 public:
  // Validates config (ConfigError "sensors.range_image.*") and allocates every buffer.
  explicit RangeImageProjector(const RangeImageConfig& config);

  const RangeImageConfig& config() const { return config_; }
  int width() const { return config_.width; }
  int height() const { return config_.height; }

  // Projects columns [0, count) of points (3 x N, sensor frame) after rotating them by
  // projection_from_sensor, then filters. No allocation.
  void Project(const Eigen::Ref<const Eigen::Matrix3Xf>& points, int count,
               const Eigen::Matrix3d& projection_from_sensor);

  // Results of the last Project.
  const Eigen::MatrixXf& range() const { return range_; }  // (height x width), metres
  const ByteImage& mask() const { return mask_; }          // (height x width), 1 = measured

  // Pixel of a direction in the projection frame; false if outside the elevation band.
  bool PixelOf(double x, double y, double z, int* row, int* col) const;
  // Azimuth and elevation (deg) of the centre of a pixel.
  double ColumnAzimuthDeg(int col) const;
  double RowElevationDeg(int row) const;

 private:
  RangeImageConfig config_;
  double el_min_ = 0.0, el_max_ = 0.0;  // rad
  Eigen::MatrixXf range_;               // (height x width) output
  Eigen::MatrixXf scratch_;             // (height x width) median output before swapping back
  ByteImage mask_;                      // (height x width) measured pixels
  ByteImage has_value_;                 // (height x width) measured or filled pixels
  NearestFill nearest_;
};

// How far the LiDAR locates its returns exactly for the range image (Lidar::Scan's
// located_range): the image clips ranges at its max_range, so a return beyond only needs to
// exist; ten range-noise sigmas more keep a noisy range from falling back under the clip.
double LidarLocatedRange(const SensorsConfig& sensors);

}  // namespace hmloco
