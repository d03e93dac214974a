// Noise models of the simulated sensors, each drawing from the caller's Rng (seeded per env), so
// a seed names the same noisy frames everywhere.
//
// Depth images (metres, 0 = invalid): noise is added to valid pixels below max_range only (a
// pixel at max_range means "no surface in range" and stays so); results are clipped to
// [0, max_range]. LiDAR clouds (3 x N, sensor frame): range noise moves each point along its ray.
#pragma once

#include <Eigen/Core>

#include "envs/random.h"
#include "envs/sensors/sensor_config.h"
#include "perception/image_filters.h"

namespace hmloco {

// Stereo depth error of a D435-like camera: RMS_z = z^2 * subpixel / (f * baseline), f in pixels
// at the native resolution, f = (native_width / 2) / tan(native_hfov / 2).
double StereoFocalPixels(const DepthNoiseConfig& config);
double StereoDepthStd(double z, const DepthNoiseConfig& config);

// Adds N(0, std) to each valid pixel.
void AddGaussianDepthNoise(double std, double max_range, Rng& rng, Eigen::MatrixXf* depth);
// Adds N(0, StereoDepthStd(z)) to each valid pixel.
void AddStereoDepthNoise(const DepthNoiseConfig& config, double max_range, Rng& rng,
                         Eigen::MatrixXf* depth);
// Marks edge pixels: valid pixels with a valid 4-neighbour whose depth differs by > threshold.
void FindDepthEdges(const Eigen::MatrixXf& depth, double threshold, ByteImage* edges);
// Sets each edge pixel to 0 with probability prob; returns the number dropped.
int ApplyEdgeDropout(const ByteImage& edges, double prob, Rng& rng, Eigen::MatrixXf* depth);
// Sets to 0 the pixels of random ellipses (random centre, size, aspect and orientation) covering
// a share ~ U(0, max_share) of the image, at most max_share exactly; returns the pixels masked.
int ApplyOcclusionMask(double max_share, int max_blobs, Rng& rng, Eigen::MatrixXf* depth);

// All depth noise of the config on one image size: stereo, Gaussian, edge dropout (edges of the
// clean image), occlusion masks. No allocation per call.
class DepthNoiseModel {
 public:
  DepthNoiseModel(const DepthNoiseConfig& config, int rows, int cols, double max_range);
  const DepthNoiseConfig& config() const { return config_; }
  void Apply(Rng& rng, Eigen::MatrixXf* depth);
  // The same on an image stored row-major (the dataset's and the EDS's layout: index
  // row * cols + col), in place; the same draws as Apply on that image.
  void ApplyRowMajor(Rng& rng, float* pixels);

 private:
  DepthNoiseConfig config_;
  double max_range_;
  ByteImage edges_;       // (rows x cols)
  Eigen::MatrixXf image_;  // (rows x cols) ApplyRowMajor's copy
};

// LiDAR range noise N(0, range_std) along each point's ray, then dropped returns (probability
// dropout_prob) and points pushed inside the blind zone; survivors keep their order and are
// compacted to the first columns. Returns the new count.
class LidarNoiseModel {
 public:
  explicit LidarNoiseModel(const LidarNoiseConfig& config);
  const LidarNoiseConfig& config() const { return config_; }
  int Apply(Rng& rng, Eigen::Matrix3Xf* points, int count) const;

 private:
  LidarNoiseConfig config_;
};

}  // namespace hmloco
