#include "perception/sensor_noise.h"

#include <algorithm>
#include <cmath>

namespace hmloco {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

bool Noisable(float z, double max_range) { return z > 0.0f && z < max_range; }

float ClipDepth(double z, double max_range) {
  return static_cast<float>(std::clamp(z, 0.0, max_range));
}

}  // namespace

double StereoFocalPixels(const DepthNoiseConfig& config) {
  return 0.5 * config.native_width / std::tan(0.5 * config.native_hfov_deg * kDegToRad);
}

double StereoDepthStd(double z, const DepthNoiseConfig& config) {
  return z * z * config.stereo_subpixel / (StereoFocalPixels(config) * config.stereo_baseline);
}

void AddGaussianDepthNoise(double std, double max_range, Rng& rng, Eigen::MatrixXf* depth) {
  if (std <= 0.0) return;
  float* z = depth->data();
  for (Eigen::Index k = 0; k < depth->size(); ++k) {
    if (Noisable(z[k], max_range)) z[k] = ClipDepth(z[k] + std * rng.Normal(), max_range);
  }
}

void AddStereoDepthNoise(const DepthNoiseConfig& config, double max_range, Rng& rng,
                         Eigen::MatrixXf* depth) {
  const double scale =
      config.stereo_subpixel / (StereoFocalPixels(config) * config.stereo_baseline);
  float* z = depth->data();
  for (Eigen::Index k = 0; k < depth->size(); ++k) {
    if (!Noisable(z[k], max_range)) continue;
    const double zk = z[k];
    z[k] = ClipDepth(zk + zk * zk * scale * rng.Normal(), max_range);
  }
}

void FindDepthEdges(const Eigen::MatrixXf& depth, double threshold, ByteImage* edges) {
  const int rows = static_cast<int>(depth.rows()), cols = static_cast<int>(depth.cols());
  if (edges->rows() != rows || edges->cols() != cols) edges->resize(rows, cols);
  edges->setZero();
  const float th = static_cast<float>(threshold);
  const auto mark = [&](int r0, int c0, int r1, int c1) {
    const float a = depth(r0, c0), b = depth(r1, c1);
    if (a > 0.0f && b > 0.0f && std::abs(a - b) > th) {
      (*edges)(r0, c0) = 1;
      (*edges)(r1, c1) = 1;
    }
  };
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      if (r + 1 < rows) mark(r, c, r + 1, c);
      if (c + 1 < cols) mark(r, c, r, c + 1);
    }
  }
}

int ApplyEdgeDropout(const ByteImage& edges, double prob, Rng& rng, Eigen::MatrixXf* depth) {
  if (prob <= 0.0) return 0;
  int dropped = 0;
  for (Eigen::Index k = 0; k < depth->size(); ++k) {
    if (edges.data()[k] && rng.Bernoulli(prob)) {
      depth->data()[k] = 0.0f;
      ++dropped;
    }
  }
  return dropped;
}

int ApplyOcclusionMask(double max_share, int max_blobs, Rng& rng, Eigen::MatrixXf* depth) {
  const int rows = static_cast<int>(depth->rows()), cols = static_cast<int>(depth->cols());
  const int target = static_cast<int>(std::floor(rng.Uniform(0.0, max_share) * rows * cols));
  if (target <= 0) return 0;
  const int blobs = 1 + rng.UniformInt(std::max(max_blobs, 1));
  int masked = 0;
  // Extra blobs make up for pixels outside the image or already masked; the cap bounds the work.
  for (int b = 0; b < 4 * blobs && masked < target; ++b) {
    const int blobs_left = std::max(1, blobs - b);
    const int want = (target - masked + blobs_left - 1) / blobs_left;  // pixels for this blob
    const double aspect = rng.Uniform(0.3, 1.0);
    const double a = std::sqrt(want / (M_PI * aspect));  // semi-axes a >= b, area = want
    const double bb = aspect * a;
    const double theta = rng.Uniform(0.0, M_PI);
    const double cr = rng.Uniform(0.0, rows), cc = rng.Uniform(0.0, cols);
    const double ct = std::cos(theta), st = std::sin(theta);
    const int r0 = std::max(0, static_cast<int>(std::floor(cr - a))),
              r1 = std::min(rows - 1, static_cast<int>(std::ceil(cr + a)));
    const int c0 = std::max(0, static_cast<int>(std::floor(cc - a))),
              c1 = std::min(cols - 1, static_cast<int>(std::ceil(cc + a)));
    for (int c = c0; c <= c1 && masked < target; ++c) {
      for (int r = r0; r <= r1 && masked < target; ++r) {
        const double dr = r + 0.5 - cr, dc = c + 0.5 - cc;
        const double p = ct * dc + st * dr, q = -st * dc + ct * dr;
        if ((p * p) / (a * a) + (q * q) / (bb * bb) > 1.0) continue;
        if ((*depth)(r, c) == 0.0f) continue;  // already invalid: does not count as masked
        (*depth)(r, c) = 0.0f;
        ++masked;
      }
    }
  }
  return masked;
}

DepthNoiseModel::DepthNoiseModel(const DepthNoiseConfig& config, int rows, int cols,
                                 double max_range)
    : config_((ValidateDepthNoiseConfig(config), config)), max_range_(max_range) {
  edges_.resize(rows, cols);
  image_.resize(rows, cols);
}

void DepthNoiseModel::ApplyRowMajor(Rng& rng, float* pixels) {
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajor> view(pixels, image_.rows(), image_.cols());
  image_ = view;
  Apply(rng, &image_);
  view = image_;
}

void DepthNoiseModel::Apply(Rng& rng, Eigen::MatrixXf* depth) {
  const bool edge_dropout = config_.edge_dropout_prob > 0.0;
  if (edge_dropout) FindDepthEdges(*depth, config_.edge_threshold, &edges_);
  if (config_.stereo) AddStereoDepthNoise(config_, max_range_, rng, depth);
  AddGaussianDepthNoise(config_.gaussian_std, max_range_, rng, depth);
  if (edge_dropout) ApplyEdgeDropout(edges_, config_.edge_dropout_prob, rng, depth);
  if (config_.occlusion_max_share > 0.0) {
    ApplyOcclusionMask(config_.occlusion_max_share, config_.occlusion_max_blobs, rng, depth);
  }
}

LidarNoiseModel::LidarNoiseModel(const LidarNoiseConfig& config)
    : config_((ValidateLidarNoiseConfig(config), config)) {}

int LidarNoiseModel::Apply(Rng& rng, Eigen::Matrix3Xf* points, int count) const {
  int kept = 0;
  count = std::min<int>(count, static_cast<int>(points->cols()));
  for (int k = 0; k < count; ++k) {
    if (config_.dropout_prob > 0.0 && rng.Bernoulli(config_.dropout_prob)) continue;
    const Eigen::Vector3f p = points->col(k);
    const double r = p.norm();
    if (!(r > 0.0)) continue;
    const double noisy = config_.range_std > 0.0 ? r + config_.range_std * rng.Normal() : r;
    if (noisy < config_.blind_zone || noisy <= 0.0) continue;
    points->col(kept++) = p * static_cast<float>(noisy / r);
  }
  return kept;
}

}  // namespace hmloco
