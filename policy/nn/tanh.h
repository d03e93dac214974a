// Tanh: y = tanh(x); dy/dx = 1 - y^2 (from the cached output).
#pragma once

#include <string>

#include "policy/nn/module.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

class Tanh : public Module {
 public:
  const Matrix& Forward(const Matrix& x) override;
  const Matrix& Backward(const Matrix& grad_out) override;
  std::string TypeName() const override { return "Tanh"; }

 private:
  Matrix output_;      // (dim x batch)
  Matrix grad_input_;  // (dim x batch)
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
