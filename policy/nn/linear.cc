#include "policy/nn/linear.h"

#include <cmath>
#include <stdexcept>

#include "policy/nn/init.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

Linear::Linear(int in_dim, int out_dim, std::mt19937_64& rng) {
  if (in_dim <= 0 || out_dim <= 0) {
    throw std::invalid_argument("Linear: dimensions must be positive, got in=" +
                                std::to_string(in_dim) + " out=" + std::to_string(out_dim));
  }
  weight_.resize(out_dim, in_dim);
  bias_.resize(out_dim, 1);
  const double bound = 1.0 / std::sqrt(static_cast<double>(in_dim));
  FillUniform(weight_, bound, rng);
  FillUniform(bias_, bound, rng);
  weight_grad_.setZero(out_dim, in_dim);
  bias_grad_.setZero(out_dim, 1);
}

const Matrix& Linear::Forward(const Matrix& x) {
  if (x.rows() != weight_.cols()) {
    throw std::invalid_argument("Linear::Forward: input has " + std::to_string(x.rows()) +
                                " rows, expected " + std::to_string(weight_.cols()));
  }
  input_ = x;  // no allocation while the batch size is unchanged
  output_.resize(weight_.rows(), x.cols());
  output_.noalias() = weight_ * x;
  output_.colwise() += bias_.col(0);
  return output_;
}

const Matrix& Linear::Backward(const Matrix& grad_out) {
  weight_grad_.noalias() += grad_out * input_.transpose();
  bias_grad_.col(0) += grad_out.rowwise().sum();
  if (!input_grad_enabled_) {
    grad_input_.resize(0, 0);
    return grad_input_;
  }
  grad_input_.resize(weight_.cols(), grad_out.cols());
  grad_input_.noalias() = weight_.transpose() * grad_out;
  return grad_input_;
}

std::vector<Param> Linear::Parameters() {
  const int out = static_cast<int>(weight_.rows());
  return {{"weight", &weight_, &weight_grad_},  // (out, in) as PyTorch's
          {"bias", &bias_, &bias_grad_, {out}}};
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
