// ELU: y = x for x > 0, alpha (exp(x) - 1) otherwise. Caches only the output: dy/dx is 1 where
// y > 0 and y + alpha elsewhere.
#pragma once

#include <string>

#include "policy/nn/module.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

class Elu : public Module {
 public:
  explicit Elu(double alpha = 1.0) : alpha_(static_cast<Scalar>(alpha)) {}
  const Matrix& Forward(const Matrix& x) override;
  const Matrix& Backward(const Matrix& grad_out) override;
  std::string TypeName() const override { return "ELU"; }

 private:
  Scalar alpha_;
  Matrix output_;      // (dim x batch)
  Matrix grad_input_;  // (dim x batch)
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
