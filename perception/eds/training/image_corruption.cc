#include "perception/eds/training/image_corruption.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hmloco::eds {

int64_t CorruptImages(const ModalityConfig& modality, const CorruptionConfig& config,
                      std::mt19937_64& rng, nn::Matrix* frames) {
  const int h = modality.raw_height, w = modality.raw_width, hw = h * w;
  // std:: distributions, unlike the rest of the code base (policy/nn/random.h): their streams are
  // libstdc++'s (Debian 12's, the supported toolchain), and every documented EDS result was
  // trained on them, so replacing them would make those results irreproducible.
  std::normal_distribution<double> noise(0.0, config.noise_std > 0 ? config.noise_std : 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> rect_count(1, config.occlusion_max_rects);
  std::vector<char> occluded(hw);  // (H*W) this frame's occlusion mask
  int64_t total = 0;
  for (Eigen::Index n = 0; n < frames->cols(); ++n) {
    nn::Scalar* f = frames->col(n).data();
    if (config.noise_std > 0) {
      for (int i = 0; i < hw; ++i) {
        f[i] = std::max<nn::Scalar>(0, f[i] + static_cast<nn::Scalar>(noise(rng)));
      }
    }
    if (config.occlusion_max_share <= 0) continue;
    std::fill(occluded.begin(), occluded.end(), 0);
    const int k = rect_count(rng);
    const double rect_area = unit(rng) * config.occlusion_max_share * hw / k;
    for (int r = 0; r < k; ++r) {
      const double aspect = 0.5 * std::pow(4.0, unit(rng));  // log-uniform in [0.5, 2]
      // floor keeps rw * rh <= rect_area, so the union stays within the share.
      const int rw = std::min(w, static_cast<int>(std::floor(std::sqrt(rect_area * aspect))));
      const int rh = rw > 0 ? std::min(h, static_cast<int>(std::floor(rect_area / rw))) : 0;
      if (rw <= 0 || rh <= 0) continue;
      const int x0 = std::uniform_int_distribution<int>(0, w - rw)(rng);
      const int y0 = std::uniform_int_distribution<int>(0, h - rh)(rng);
      for (int y = y0; y < y0 + rh; ++y) {
        std::fill(occluded.begin() + y * w + x0, occluded.begin() + y * w + x0 + rw, 1);
      }
    }
    for (int i = 0; i < hw; ++i) {
      if (!occluded[i]) continue;
      ++total;
      for (int c = 0; c < modality.raw_channels; ++c) f[c * hw + i] = 0;
    }
  }
  return total;
}

}  // namespace hmloco::eds
