// Regression losses, averaged over all elements of (dim x batch). Each returns the loss and, when
// grad is not null, writes dLoss/dPred into *grad (resized to pred's shape).
#pragma once

#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

// mean((pred - target)^2); grad = 2 (pred - target) / N.
double MseLoss(const Matrix& pred, const Matrix& target, Matrix* grad);

// mean(|pred - target|); grad = sign(pred - target) / N (0 where equal).
double L1Loss(const Matrix& pred, const Matrix& target, Matrix* grad);

// Huber (torch's HuberLoss): mean of 0.5 d^2 where |d| <= delta, delta (|d| - 0.5 delta)
// elsewhere; grad = clamp(d, -delta, delta) / N.
double HuberLoss(const Matrix& pred, const Matrix& target, double delta, Matrix* grad);

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
