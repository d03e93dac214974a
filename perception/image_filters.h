// Small image operations on sparse images (a value per pixel plus a "has value" flag), used by
// the LiDAR range image: row-wise gap filling, nearest-neighbour filling and a 3x3 median. Images
// are Eigen (rows x cols) matrices indexed (row, col). With wrap_columns the first and last
// columns are neighbours (a 360-degree panorama); rows never wrap.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hmloco {

using ByteImage = Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic>;

// Fills each run of at most max_gap pixels without a value that lies between two pixels with a
// value in the same row, by linear interpolation between those two; sets has_value on them.
void FillRowGaps(int max_gap, bool wrap_columns, Eigen::MatrixXf* image, ByteImage* has_value);

// Replaces the value of each pixel with has_value and !keep by the median of the values in its
// 3x3 neighbourhood that have a value (itself included; the lower median for an even count).
// Pixels without a value, and pixels with keep set, are copied. keep may be null (no pixel kept).
// in and out must be different images of the same size.
void Median3x3(const Eigen::MatrixXf& in, const ByteImage& has_value, const ByteImage* keep,
               bool wrap_columns, Eigen::MatrixXf* out);

// Gives each pixel without a value the value of the nearest pixel with one (4-neighbour steps;
// ties go to the first reached in a breadth-first search from all valued pixels in memory order)
// when it lies within max_distance steps; sets has_value on the filled pixels.
class NearestFill {
 public:
  NearestFill() = default;
  NearestFill(int rows, int cols) { Resize(rows, cols); }
  void Resize(int rows, int cols);
  void Apply(int max_distance, bool wrap_columns, Eigen::MatrixXf* image, ByteImage* has_value);

 private:
  std::vector<int> queue_;     // (rows*cols) pixel indices, column-major
  std::vector<int> distance_;  // (rows*cols) steps to the nearest valued pixel, -1 = unreached
};

}  // namespace hmloco
