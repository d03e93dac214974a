#include "policy/gaussian.h"

#include <cmath>

namespace hmloco {
namespace {
constexpr double kHalfLog2Pi = 0.91893853320467274178;  // 0.5 * log(2 pi)
}  // namespace

template <typename T>
void GaussianLogProb(const GaussianMat<T>& actions, const GaussianMat<T>& mean,
                     const GaussianMat<T>& log_std, GaussianMat<T>* log_prob) {
  const Eigen::Index batch = actions.cols();
  const Eigen::Array<T, Eigen::Dynamic, 1> inv_std = (-log_std.col(0).array()).exp();
  const T constant = static_cast<T>(-log_std.template cast<double>().sum() -
                                    kHalfLog2Pi * static_cast<double>(log_std.rows()));
  log_prob->resize(1, batch);
  for (Eigen::Index b = 0; b < batch; ++b) {
    const T sq = ((actions.col(b) - mean.col(b)).array() * inv_std).square().sum();
    (*log_prob)(0, b) = T(-0.5) * sq + constant;
  }
}

template <typename T>
void GaussianLogProbBackward(const GaussianMat<T>& actions, const GaussianMat<T>& mean,
                             const GaussianMat<T>& log_std, const GaussianMat<T>& grad_log_prob,
                             GaussianMat<T>* grad_mean, GaussianMat<T>* grad_log_std) {
  // d log_prob / d mean = (a - mu) / sigma^2; d log_prob / d log_std = ((a - mu) / sigma)^2 - 1.
  const Eigen::Array<T, Eigen::Dynamic, 1> inv_var = (T(-2) * log_std.col(0).array()).exp();
  grad_mean->resize(actions.rows(), actions.cols());
  grad_mean->noalias() = actions - mean;  // the difference, scaled in place below
  // sum_b g_b (a - mu)_ib^2 as one matrix-vector product.
  const Eigen::Matrix<T, Eigen::Dynamic, 1> diff_sq_g =
      grad_mean->array().square().matrix() * grad_log_prob.row(0).transpose();
  const double grad_sum = grad_log_prob.template cast<double>().sum();
  grad_log_std->col(0).array() +=
      (diff_sq_g.array().template cast<double>() * inv_var.template cast<double>() - grad_sum)
          .template cast<T>();
  grad_mean->array().colwise() *= inv_var;
  grad_mean->array().rowwise() *= grad_log_prob.row(0).array();
}

template <typename T>
double GaussianEntropy(const GaussianMat<T>& log_std) {
  return static_cast<double>(log_std.rows()) * (0.5 + kHalfLog2Pi) +
         log_std.template cast<double>().sum();
}

template <typename T>
double GaussianKlMean(const GaussianMat<T>& old_mean, const GaussianMat<T>& old_log_std,
                      const GaussianMat<T>& mean, const GaussianMat<T>& log_std) {
  // KL = sum_i log(s_i / s_old_i) + (s_old_i^2 + (mu_old_i - mu_i)^2) / (2 s_i^2) - 1/2.
  const Eigen::Index batch = mean.cols();
  if (batch == 0) return 0.0;
  const Eigen::ArrayXd ls = log_std.col(0).template cast<double>().array();
  const Eigen::ArrayXd old_ls = old_log_std.col(0).template cast<double>().array();
  const Eigen::ArrayXd inv_2var = 0.5 * (-2.0 * ls).exp();
  const double constant = ((ls - old_ls) + (2.0 * old_ls).exp() * inv_2var - 0.5).sum();
  double sum_sq = 0.0;
  for (Eigen::Index b = 0; b < batch; ++b) {
    sum_sq +=
        ((old_mean.col(b) - mean.col(b)).template cast<double>().array().square() * inv_2var).sum();
  }
  return constant + sum_sq / static_cast<double>(batch);
}

#define HMLOCO_INSTANTIATE_GAUSSIAN(T)                                                   \
  template void GaussianLogProb<T>(const GaussianMat<T>&, const GaussianMat<T>&,         \
                                   const GaussianMat<T>&, GaussianMat<T>*);              \
  template void GaussianLogProbBackward<T>(const GaussianMat<T>&, const GaussianMat<T>&, \
                                           const GaussianMat<T>&, const GaussianMat<T>&, \
                                           GaussianMat<T>*, GaussianMat<T>*);            \
  template double GaussianEntropy<T>(const GaussianMat<T>&);                             \
  template double GaussianKlMean<T>(const GaussianMat<T>&, const GaussianMat<T>&,        \
                                    const GaussianMat<T>&, const GaussianMat<T>&);

HMLOCO_INSTANTIATE_GAUSSIAN(float)
HMLOCO_INSTANTIATE_GAUSSIAN(double)
#undef HMLOCO_INSTANTIATE_GAUSSIAN

}  // namespace hmloco
