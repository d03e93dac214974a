// The PPO loss terms and their gradients, as pure functions of (1 x batch) matrices (the
// Gaussian log-prob, entropy and KL are in policy/gaussian.h). Instantiated for float (training)
// and double (finite-difference tests). Gradients are those of the batch means the losses
// report, i.e. they already carry the 1 / batch factor.
#pragma once

#include <Eigen/Core>

namespace hmloco::rl {

template <typename T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

struct SurrogateStats {
  double loss = 0.0;           // mean_b max(-A r, -A clip(r, 1 - eps, 1 + eps))
  double clip_fraction = 0.0;  // share of samples with |r - 1| > eps
};

// The clipped surrogate with r = exp(log_prob - old_log_prob); all (1 x batch). Writes
// dLoss/dlog_prob (1 x batch): -A r / batch where the unclipped term is the active maximum
// (inside the clip range, or outside it on the pessimistic side), 0 where the clipped constant
// is.
template <typename T>
SurrogateStats ClippedSurrogate(const Mat<T>& log_prob, const Mat<T>& old_log_prob,
                                const Mat<T>& advantages, T clip, Mat<T>* grad_log_prob);

// mean_b (v - R)^2, or with clipping (rsl_rl) mean_b max((v - R)^2, (v_c - R)^2) with
// v_c = v_old + clamp(v - v_old, -clip, clip); all (1 x batch). Writes dLoss/dv (1 x batch).
template <typename T>
double ValueLoss(const Mat<T>& values, const Mat<T>& old_values, const Mat<T>& returns, T clip,
                 bool clipped, Mat<T>* grad_values);

}  // namespace hmloco::rl
