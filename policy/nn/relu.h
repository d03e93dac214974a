// ReLU: y = max(x, 0); dy/dx = 1 where y > 0 (0 at the kink).
#pragma once

#include <string>

#include "policy/nn/module.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

class Relu : public Module {
 public:
  const Matrix& Forward(const Matrix& x) override;
  const Matrix& Backward(const Matrix& grad_out) override;
  std::string TypeName() const override { return "ReLU"; }

 private:
  Matrix output_;      // (dim x batch)
  Matrix grad_input_;  // (dim x batch)
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
