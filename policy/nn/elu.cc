#include "policy/nn/elu.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

const Matrix& Elu::Forward(const Matrix& x) {
  output_.resize(x.rows(), x.cols());
  // Branch-free so Eigen vectorizes: for x > 0 the exp term is expm1(0) = 0.
  output_.array() = x.array().cwiseMax(Scalar(0)) + alpha_ * x.array().cwiseMin(Scalar(0)).expm1();
  return output_;
}

const Matrix& Elu::Backward(const Matrix& grad_out) {
  grad_input_.resize(grad_out.rows(), grad_out.cols());
  grad_input_.array() =
      (output_.array() > Scalar(0))
          .select(grad_out.array(), grad_out.array() * (output_.array() + alpha_));
  return grad_input_;
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
