// Fully connected layer: Y = W X + b, X (in x batch), W (out x in), b (out x 1).
#pragma once

#include <random>
#include <string>
#include <vector>

#include "policy/nn/module.h"
#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

class Linear : public Module {
 public:
  // PyTorch's default initialization: weight and bias ~ U(-1/sqrt(in), 1/sqrt(in)), drawn from
  // rng (weight column-major first, then bias). Use InitOrthogonal (init.h) for the PPO recipe.
  Linear(int in_dim, int out_dim, std::mt19937_64& rng);

  const Matrix& Forward(const Matrix& x) override;
  // Accumulates weight_grad += grad_out x^T and bias_grad += rowsum(grad_out). Returns W^T
  // grad_out, or an empty (0 x 0) matrix when input gradients are disabled.
  const Matrix& Backward(const Matrix& grad_out) override;
  std::vector<Param> Parameters() override;
  std::string TypeName() const override { return "Linear"; }

  // The first layer of a network fed by observations needs no input gradient; disabling it
  // saves one GEMM of (in x out x batch) per Backward.
  void set_input_grad_enabled(bool enabled) { input_grad_enabled_ = enabled; }
  bool input_grad_enabled() const { return input_grad_enabled_; }

  int in_dim() const { return static_cast<int>(weight_.cols()); }
  int out_dim() const { return static_cast<int>(weight_.rows()); }
  Matrix& weight() { return weight_; }
  const Matrix& weight() const { return weight_; }
  Matrix& bias() { return bias_; }
  const Matrix& bias() const { return bias_; }
  Matrix& weight_grad() { return weight_grad_; }
  Matrix& bias_grad() { return bias_grad_; }

 private:
  Matrix weight_;       // (out x in)
  Matrix bias_;         // (out x 1)
  Matrix weight_grad_;  // (out x in)
  Matrix bias_grad_;    // (out x 1)
  Matrix input_;        // (in x batch) cached by Forward
  Matrix output_;       // (out x batch)
  Matrix grad_input_;   // (in x batch)
  bool input_grad_enabled_ = true;
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
