#include "policy/nn/adam.h"

#include <cmath>
#include <stdexcept>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

Adam::Adam(std::vector<Param> params, const AdamOptions& options)
    : params_(std::move(params)), options_(options) {
  for (const Param& p : params_) {
    if (p.value == nullptr || p.grad == nullptr) {
      throw std::invalid_argument("Adam: parameter '" + p.name + "' has no value or grad");
    }
    exp_avg_.push_back(Matrix::Zero(p.value->rows(), p.value->cols()));
    exp_avg_sq_.push_back(Matrix::Zero(p.value->rows(), p.value->cols()));
  }
}

void Adam::Step() {
  ++step_count_;
  const double t = static_cast<double>(step_count_);
  const Scalar b1 = static_cast<Scalar>(options_.beta1);
  const Scalar b2 = static_cast<Scalar>(options_.beta2);
  // 1 - beta in double, then rounded (as PyTorch passes value=1 - beta2): in float, 1 - float(0.999)
  // is 1.3e-5 (relative) below 0.001, and the second moment with it.
  const Scalar one_minus_b1 = static_cast<Scalar>(1.0 - options_.beta1);
  const Scalar one_minus_b2 = static_cast<Scalar>(1.0 - options_.beta2);
  const double bias1 = 1.0 - std::pow(options_.beta1, t);
  const double bias2 = 1.0 - std::pow(options_.beta2, t);
  // p -= lr / bias1 * m / (sqrt(v) / sqrt(bias2) + eps)
  const Scalar step_size = static_cast<Scalar>(options_.lr / bias1);
  const Scalar inv_sqrt_bias2 = static_cast<Scalar>(1.0 / std::sqrt(bias2));
  const Scalar eps = static_cast<Scalar>(options_.eps);
  const Scalar wd = static_cast<Scalar>(options_.weight_decay);
  const Scalar decay = static_cast<Scalar>(1.0 - options_.lr * options_.weight_decay);
  for (size_t i = 0; i < params_.size(); ++i) {
    auto p = params_[i].value->array();
    auto g = params_[i].grad->array();
    auto m = exp_avg_[i].array();
    auto v = exp_avg_sq_[i].array();
    if (options_.weight_decay != 0.0 && options_.decoupled_weight_decay) {
      p *= decay;
    }
    if (options_.weight_decay != 0.0 && !options_.decoupled_weight_decay) {
      m = b1 * m + one_minus_b1 * (g + wd * p);
      v = b2 * v + one_minus_b2 * (g + wd * p).square();
    } else {
      m = b1 * m + one_minus_b1 * g;
      v = b2 * v + one_minus_b2 * g.square();
    }
    p -= step_size * m / (v.sqrt() * inv_sqrt_bias2 + eps);
  }
}

void Adam::ZeroGrad() {
  for (Param& p : params_) p.grad->setZero();
}

std::vector<std::pair<std::string, Matrix*>> Adam::StateTensors() {
  std::vector<std::pair<std::string, Matrix*>> tensors;
  for (size_t i = 0; i < params_.size(); ++i) {
    tensors.emplace_back(params_[i].name + ".exp_avg", &exp_avg_[i]);
    tensors.emplace_back(params_[i].name + ".exp_avg_sq", &exp_avg_sq_[i]);
  }
  return tensors;
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
