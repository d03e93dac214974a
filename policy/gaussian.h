// The diagonal Gaussian policy distribution with a state-independent log-std:
// pi(a|s) = N(mean(s), diag(exp(log_std))^2). Pure functions of (dim x batch) matrices,
// instantiated for float (training) and double (finite-difference tests).
#pragma once

#include <Eigen/Core>

namespace hmloco {

template <typename T>
using GaussianMat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

// log pi(a|s) per sample: actions, mean (action_dim x batch); log_std (action_dim x 1);
// log_prob -> (1 x batch).
template <typename T>
void GaussianLogProb(const GaussianMat<T>& actions, const GaussianMat<T>& mean,
                     const GaussianMat<T>& log_std, GaussianMat<T>* log_prob);

// Chains dL/dlog_prob (1 x batch) through GaussianLogProb: writes dL/dmean
// (action_dim x batch) and ADDS dL/dlog_std (action_dim x 1) into grad_log_std.
template <typename T>
void GaussianLogProbBackward(const GaussianMat<T>& actions, const GaussianMat<T>& mean,
                             const GaussianMat<T>& log_std, const GaussianMat<T>& grad_log_prob,
                             GaussianMat<T>* grad_mean, GaussianMat<T>* grad_log_std);

// Entropy per sample (the same for every sample): sum_i (0.5 + 0.5 log(2 pi) + log_std_i).
// Its gradient w.r.t. every log_std_i is 1.
template <typename T>
double GaussianEntropy(const GaussianMat<T>& log_std);

// Mean over the batch of KL(old || new), summed over action dims (rsl_rl's adaptive-lr KL).
template <typename T>
double GaussianKlMean(const GaussianMat<T>& old_mean, const GaussianMat<T>& old_log_std,
                      const GaussianMat<T>& mean, const GaussianMat<T>& log_std);

}  // namespace hmloco
