#include "rl/adaptive_lr.h"

#include <algorithm>

namespace hmloco::rl {

double AdaptLearningRate(double lr, double kl, const AdaptiveLrConfig& config) {
  if (kl > 2.0 * config.desired_kl) {
    lr /= config.factor;
  } else if (kl < 0.5 * config.desired_kl && kl > 0.0) {
    lr *= config.factor;
  }
  return std::clamp(lr, config.min_lr, config.max_lr);
}

}  // namespace hmloco::rl
