// LayerNorm over the feature dimension, per column (sample):
//   y = gain * (x - mean(x)) / sqrt(var(x) + eps) + bias,
// with the biased variance (as torch.nn.LayerNorm); gain (dim x 1) starts at 1, bias at 0.
#pragma once

#include <string>
#include <vector>

#include "policy/nn/module.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

class LayerNorm : public Module {
 public:
  explicit LayerNorm(int dim, double eps = 1e-5);
  const Matrix& Forward(const Matrix& x) override;
  const Matrix& Backward(const Matrix& grad_out) override;
  std::vector<Param> Parameters() override;
  std::string TypeName() const override { return "LayerNorm"; }

  int dim() const { return static_cast<int>(gain_.rows()); }
  Matrix& gain() { return gain_; }
  Matrix& bias() { return bias_; }

 private:
  Scalar eps_;
  Matrix gain_;        // (dim x 1)
  Matrix bias_;        // (dim x 1)
  Matrix gain_grad_;   // (dim x 1)
  Matrix bias_grad_;   // (dim x 1)
  Matrix x_hat_;       // (dim x batch) normalized input
  Matrix inv_std_;     // (1 x batch)
  Matrix output_;      // (dim x batch)
  Matrix grad_x_hat_;  // (dim x batch)
  Matrix mean_a_;      // (1 x batch) mean of dL/dx_hat
  Matrix mean_b_;      // (1 x batch) mean of dL/dx_hat * x_hat
  Matrix grad_input_;  // (dim x batch)
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
