// The PPO loss terms and their gradients, as pure functions of (dim x batch) matrices. A Gaussian
// policy with a state-independent log-std: pi(a|s) = N(mean(s), diag(exp(log_std))^2).
// Instantiated for float (training) and double (finite-difference tests). Gradients are those
// of the batch means the losses report, i.e. they already carry the 1 / batch factor.
#pragma once

#include <Eigen/Core>

namespace hmloco::rl {

template <typename T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

// log pi(a|s) per sample: actions, mean (action_dim x batch); log_std (action_dim x 1);
// log_prob -> (1 x batch).
template <typename T>
void GaussianLogProb(const Mat<T>& actions, const Mat<T>& mean, const Mat<T>& log_std,
                     Mat<T>* log_prob);

// Chains dL/dlog_prob (1 x batch) through GaussianLogProb: writes dL/dmean (action_dim x batch)
// and ADDS dL/dlog_std (action_dim x 1) into grad_log_std.
template <typename T>
void GaussianLogProbBackward(const Mat<T>& actions, const Mat<T>& mean, const Mat<T>& log_std,
                             const Mat<T>& grad_log_prob, Mat<T>* grad_mean,
                             Mat<T>* grad_log_std);

// Entropy of the policy per sample (the same for every sample): sum_i (0.5 + 0.5 log(2 pi) +
// log_std_i). Its gradient w.r.t. every log_std_i is 1.
template <typename T>
double GaussianEntropy(const Mat<T>& log_std);

// Mean over the batch of KL(old || new), summed over action dims (rsl_rl's adaptive-lr KL).
template <typename T>
double GaussianKlMean(const Mat<T>& old_mean, const Mat<T>& old_log_std, const Mat<T>& mean,
                      const Mat<T>& log_std);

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
