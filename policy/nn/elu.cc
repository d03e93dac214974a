#include "policy/nn/elu.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

const Matrix& Elu::Forward(const Matrix& x) {
  output_.resize(x.rows(), x.cols());
  // Branch-free so Eigen vectorizes: for x > 0 the exp term is exp(0) - 1 = 0. exp, not expm1:
  // Eigen 3.4 has no packet expm1, which made the layer ~10x slower; the absolute error of
  // exp(x) - 1 near 0 is one ulp of 1, below what a network resolves.
  output_.array() =
      x.array().cwiseMax(Scalar(0)) + alpha_ * (x.array().cwiseMin(Scalar(0)).exp() - Scalar(1));
  return output_;
}

const Matrix& Elu::Backward(const Matrix& grad_out) {
  grad_input_.resize(grad_out.rows(), grad_out.cols());
  if (alpha_ == Scalar(1)) {
    // dy/dx = min(y, 0) + 1 (1 for y > 0, y + 1 below): branch-free, ~10x faster than the
    // select below, which Eigen 3.4 evaluates without SIMD.
    grad_input_.array() = grad_out.array() * (output_.array().cwiseMin(Scalar(0)) + Scalar(1));
  } else {
    grad_input_.array() =
        (output_.array() > Scalar(0))
            .select(grad_out.array(), grad_out.array() * (output_.array() + alpha_));
  }
  return grad_input_;
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
