#include "rl/ppo_losses.h"

#include <algorithm>
#include <cmath>

namespace hmloco::rl {
namespace {
constexpr double kHalfLog2Pi = 0.91893853320467274178;  // 0.5 * log(2 pi)
}  // namespace

template <typename T>
void GaussianLogProb(const Mat<T>& actions, const Mat<T>& mean, const Mat<T>& log_std,
                     Mat<T>* log_prob) {
  const Eigen::Index batch = actions.cols();
  const Eigen::Array<T, Eigen::Dynamic, 1> inv_std = (-log_std.col(0).array()).exp();
  const T constant = static_cast<T>(-log_std.sum() - kHalfLog2Pi * log_std.rows());
  log_prob->resize(1, batch);
  for (Eigen::Index b = 0; b < batch; ++b) {
    const T sq = ((actions.col(b) - mean.col(b)).array() * inv_std).square().sum();
    (*log_prob)(0, b) = T(-0.5) * sq + constant;
  }
}

template <typename T>
void GaussianLogProbBackward(const Mat<T>& actions, const Mat<T>& mean, const Mat<T>& log_std,
                             const Mat<T>& grad_log_prob, Mat<T>* grad_mean,
                             Mat<T>* grad_log_std) {
  const Eigen::Index batch = actions.cols();
  const Eigen::Array<T, Eigen::Dynamic, 1> inv_var = (T(-2) * log_std.col(0).array()).exp();
  grad_mean->resize(actions.rows(), batch);
  // d log_prob / d mean = (a - mu) / sigma^2; d log_prob / d log_std = ((a - mu) / sigma)^2 - 1.
  Eigen::Array<T, Eigen::Dynamic, 1> acc = Eigen::Array<T, Eigen::Dynamic, 1>::Zero(log_std.rows());
  T grad_sum = 0;
  for (Eigen::Index b = 0; b < batch; ++b) {
    const T g = grad_log_prob(0, b);
    const auto diff = (actions.col(b) - mean.col(b)).array();
    grad_mean->col(b) = (g * diff * inv_var).matrix();
    acc += g * diff.square() * inv_var;
    grad_sum += g;
  }
  grad_log_std->col(0).array() += acc - grad_sum;
}

template <typename T>
double GaussianEntropy(const Mat<T>& log_std) {
  return static_cast<double>(log_std.rows()) * (0.5 + kHalfLog2Pi) +
         static_cast<double>(log_std.sum());
}

template <typename T>
double GaussianKlMean(const Mat<T>& old_mean, const Mat<T>& old_log_std, const Mat<T>& mean,
                      const Mat<T>& log_std) {
  // KL = sum_i log(s_i / s_old_i) + (s_old_i^2 + (mu_old_i - mu_i)^2) / (2 s_i^2) - 1/2.
  const Eigen::Index batch = mean.cols();
  if (batch == 0) return 0.0;
  const Eigen::ArrayXd ls = log_std.col(0).template cast<double>().array();
  const Eigen::ArrayXd old_ls = old_log_std.col(0).template cast<double>().array();
  const Eigen::ArrayXd inv_2var = 0.5 * (-2.0 * ls).exp();
  const double constant = ((ls - old_ls) + (2.0 * old_ls).exp() * inv_2var - 0.5).sum();
  double sum_sq = 0.0;
  for (Eigen::Index b = 0; b < batch; ++b) {
    sum_sq += ((old_mean.col(b) - mean.col(b)).template cast<double>().array().square() * inv_2var)
                  .sum();
  }
  return constant + sum_sq / static_cast<double>(batch);
}

template <typename T>
SurrogateStats ClippedSurrogate(const Mat<T>& log_prob, const Mat<T>& old_log_prob,
                                const Mat<T>& advantages, T clip, Mat<T>* grad_log_prob) {
  const Eigen::Index batch = log_prob.cols();
  grad_log_prob->resize(1, batch);
  SurrogateStats stats;
  if (batch == 0) return stats;
  const T inv_batch = T(1) / static_cast<T>(batch);
  double loss_sum = 0.0;
  Eigen::Index clipped = 0;
  for (Eigen::Index b = 0; b < batch; ++b) {
    const T ratio = std::exp(log_prob(0, b) - old_log_prob(0, b));
    const T adv = advantages(0, b);
    const T unclipped_loss = -adv * ratio;
    const T clipped_loss = -adv * std::clamp(ratio, T(1) - clip, T(1) + clip);
    const bool outside = ratio < T(1) - clip || ratio > T(1) + clip;
    clipped += outside;
    // d ratio / d log_prob = ratio. The clipped term is constant outside the range; inside it
    // equals the unclipped one.
    const bool unclipped_active = !outside || unclipped_loss > clipped_loss;
    loss_sum += std::max(unclipped_loss, clipped_loss);
    (*grad_log_prob)(0, b) = unclipped_active ? -adv * ratio * inv_batch : T(0);
  }
  stats.loss = loss_sum / static_cast<double>(batch);
  stats.clip_fraction = static_cast<double>(clipped) / static_cast<double>(batch);
  return stats;
}

template <typename T>
double ValueLoss(const Mat<T>& values, const Mat<T>& old_values, const Mat<T>& returns, T clip,
                 bool clipped, Mat<T>* grad_values) {
  const Eigen::Index batch = values.cols();
  grad_values->resize(1, batch);
  if (batch == 0) return 0.0;
  const T scale = T(2) / static_cast<T>(batch);
  double loss_sum = 0.0;
  for (Eigen::Index b = 0; b < batch; ++b) {
    const T err = values(0, b) - returns(0, b);
    if (!clipped) {
      loss_sum += err * err;
      (*grad_values)(0, b) = scale * err;
      continue;
    }
    const T change = values(0, b) - old_values(0, b);
    const T clipped_value = old_values(0, b) + std::clamp(change, -clip, clip);
    const T clipped_err = clipped_value - returns(0, b);
    if (err * err >= clipped_err * clipped_err) {
      loss_sum += err * err;
      (*grad_values)(0, b) = scale * err;
    } else {
      loss_sum += clipped_err * clipped_err;
      // v_c depends on v only inside the clip range.
      const bool inside = change > -clip && change < clip;
      (*grad_values)(0, b) = inside ? scale * clipped_err : T(0);
    }
  }
  return loss_sum / static_cast<double>(batch);
}

#define HMLOCO_INSTANTIATE_PPO_LOSSES(T)                                                      \
  template void GaussianLogProb<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&, Mat<T>*);     \
  template void GaussianLogProbBackward<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&,       \
                                           const Mat<T>&, Mat<T>*, Mat<T>*);                  \
  template double GaussianEntropy<T>(const Mat<T>&);                                          \
  template double GaussianKlMean<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&,              \
                                    const Mat<T>&);                                           \
  template SurrogateStats ClippedSurrogate<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&, T, \
                                              Mat<T>*);                                       \
  template double ValueLoss<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&, T, bool, Mat<T>*);

HMLOCO_INSTANTIATE_PPO_LOSSES(float)
HMLOCO_INSTANTIATE_PPO_LOSSES(double)
#undef HMLOCO_INSTANTIATE_PPO_LOSSES

}  // namespace hmloco::rl
