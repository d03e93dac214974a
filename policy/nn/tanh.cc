#include "policy/nn/tanh.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

const Matrix& Tanh::Forward(const Matrix& x) {
  output_.resize(x.rows(), x.cols());
  output_.array() = x.array().tanh();
  return output_;
}

const Matrix& Tanh::Backward(const Matrix& grad_out) {
  grad_input_.resize(grad_out.rows(), grad_out.cols());
  grad_input_.array() = grad_out.array() * (Scalar(1) - output_.array().square());
  return grad_input_;
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
