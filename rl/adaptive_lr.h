// The KL-adaptive learning-rate rule of rsl_rl: after each minibatch, divide the learning rate
// by `factor` when the KL divergence exceeds 2 x desired, multiply it by `factor` when it is
// below desired / 2, and keep it within [min_lr, max_lr].
#pragma once

namespace hmloco::rl {

struct AdaptiveLrConfig {
  double desired_kl = 0.01;
  double factor = 1.5;
  double min_lr = 1e-5;
  double max_lr = 1e-2;
};

double AdaptLearningRate(double lr, double kl, const AdaptiveLrConfig& config);

}  // namespace hmloco::rl
