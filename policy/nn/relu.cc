#include "policy/nn/relu.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

const Matrix& Relu::Forward(const Matrix& x) {
  output_.resize(x.rows(), x.cols());
  output_.array() = x.array().cwiseMax(Scalar(0));
  return output_;
}

const Matrix& Relu::Backward(const Matrix& grad_out) {
  grad_input_.resize(grad_out.rows(), grad_out.cols());
  grad_input_.array() = (output_.array() > Scalar(0)).select(grad_out.array(), Scalar(0));
  return grad_input_;
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
