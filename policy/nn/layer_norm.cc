#include "policy/nn/layer_norm.h"

#include <stdexcept>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

LayerNorm::LayerNorm(int dim, double eps) : eps_(static_cast<Scalar>(eps)) {
  if (dim <= 0)
    throw std::invalid_argument("LayerNorm: dim must be positive, got " + std::to_string(dim));
  gain_.setOnes(dim, 1);
  bias_.setZero(dim, 1);
  gain_grad_.setZero(dim, 1);
  bias_grad_.setZero(dim, 1);
}

const Matrix& LayerNorm::Forward(const Matrix& x) {
  if (x.rows() != gain_.rows()) {
    throw std::invalid_argument("LayerNorm::Forward: input has " + std::to_string(x.rows()) +
                                " rows, expected " + std::to_string(gain_.rows()));
  }
  const Eigen::Index n = x.cols();
  const Scalar inv_dim = Scalar(1) / static_cast<Scalar>(x.rows());
  inv_std_.resize(1, n);
  x_hat_.resize(x.rows(), n);
  // Two passes (mean, then centered variance) for accuracy in float.
  inv_std_.noalias() = x.colwise().sum() * inv_dim;  // mean, for now
  x_hat_.noalias() = x - inv_std_.replicate(x.rows(), 1);
  inv_std_.array() = (x_hat_.array().square().colwise().sum() * inv_dim + eps_).rsqrt();
  x_hat_.array().rowwise() *= inv_std_.row(0).array();
  output_.resize(x.rows(), n);
  output_.array() =
      (x_hat_.array().colwise() * gain_.col(0).array()).colwise() + bias_.col(0).array();
  return output_;
}

const Matrix& LayerNorm::Backward(const Matrix& grad_out) {
  const Eigen::Index n = grad_out.cols();
  const Scalar inv_dim = Scalar(1) / static_cast<Scalar>(grad_out.rows());
  gain_grad_.col(0) += (grad_out.array() * x_hat_.array()).rowwise().sum().matrix();
  bias_grad_.col(0) += grad_out.rowwise().sum();
  grad_x_hat_.resize(grad_out.rows(), n);
  grad_x_hat_.array() = grad_out.array().colwise() * gain_.col(0).array();
  mean_a_.resize(1, n);
  mean_b_.resize(1, n);
  mean_a_.noalias() = grad_x_hat_.colwise().sum() * inv_dim;
  mean_b_.array() = (grad_x_hat_.array() * x_hat_.array()).colwise().sum() * inv_dim;
  // dx = inv_std * (dx_hat - mean(dx_hat) - x_hat * mean(dx_hat * x_hat))
  grad_input_.resize(grad_out.rows(), n);
  grad_input_.array() = grad_x_hat_.array() - mean_a_.replicate(grad_out.rows(), 1).array() -
                        x_hat_.array() * mean_b_.replicate(grad_out.rows(), 1).array();
  grad_input_.array().rowwise() *= inv_std_.row(0).array();
  return grad_input_;
}

std::vector<Param> LayerNorm::Parameters() {
  return {{"weight", &gain_, &gain_grad_, {dim()}}, {"bias", &bias_, &bias_grad_, {dim()}}};
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
