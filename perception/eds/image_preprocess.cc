#include "perception/eds/image_preprocess.h"

#include <stdexcept>

namespace hmloco::eds {

void PreprocessImages(const ModalityConfig& config, const nn::Matrix& raw, nn::Matrix* net) {
  using nn::Scalar;
  if (raw.rows() != config.raw_dim()) {
    throw std::invalid_argument(
        "eds " + config.name + " input has " + std::to_string(raw.rows()) + " rows, expected " +
        std::to_string(config.raw_dim()) + " (" + std::to_string(config.raw_channels) + " x " +
        std::to_string(config.raw_height) + " x " + std::to_string(config.raw_width) + ")");
  }
  const int f = config.downsample;
  const int rh = config.raw_height, rw = config.raw_width;
  const int h = config.height(), w = config.width();
  const Scalar offset = static_cast<Scalar>(config.input_offset);
  const Scalar inv_scale = static_cast<Scalar>(1.0 / config.input_scale);
  net->resize(config.net_dim(), raw.cols());
  if (f == 1) {
    const int plane = rh * rw;
    net->topRows(plane).array() = (raw.topRows(plane).array() - offset) * inv_scale;
    if (config.raw_channels > 1)
      net->bottomRows(raw.rows() - plane) = raw.bottomRows(raw.rows() - plane);
    return;
  }
  const Scalar inv_area = Scalar(1) / static_cast<Scalar>(f * f);
  for (Eigen::Index b = 0; b < raw.cols(); ++b) {
    const Scalar* src = raw.col(b).data();
    Scalar* dst = net->col(b).data();
    for (int c = 0; c < config.raw_channels; ++c) {
      const Scalar* plane = src + static_cast<Eigen::Index>(c) * rh * rw;
      Scalar* out = dst + static_cast<Eigen::Index>(c) * h * w;
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          Scalar sum = 0;
          for (int dy = 0; dy < f; ++dy) {
            const Scalar* row = plane + static_cast<Eigen::Index>(y * f + dy) * rw + x * f;
            for (int dx = 0; dx < f; ++dx) sum += row[dx];
          }
          const Scalar mean = sum * inv_area;
          out[y * w + x] = c == 0 ? (mean - offset) * inv_scale : mean;
        }
      }
    }
  }
}

}  // namespace hmloco::eds
