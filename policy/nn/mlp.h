// Multi-layer perceptron: Linear -> act -> Linear -> act -> ... -> Linear (no output
// activation). As a Sequential its parameter names follow PyTorch: with an activation
// "0.weight", "2.weight", ...; with "identity" no activation modules are inserted, so the
// Linear layers are "0.", "1.", ...
#pragma once

#include <random>
#include <string>
#include <vector>

#include "policy/nn/linear.h"
#include "policy/nn/sequential.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

class Mlp : public Sequential {
 public:
  // Layers start with Linear's default (PyTorch) initialization drawn from rng; call
  // InitOrthogonal for the PPO recipe. Throws std::invalid_argument on a non-positive size or
  // an unknown activation (naming it).
  Mlp(int in_dim, const std::vector<int>& hidden_dims, int out_dim, const std::string& activation,
      std::mt19937_64& rng);

  std::string TypeName() const override { return "Mlp"; }

  // Orthogonal weights and zero biases (init.h): hidden layers with hidden_gain, the last
  // layer with output_gain (rsl_rl / SB3: sqrt(2) hidden, 0.01 policy output, 1.0 value output).
  void InitOrthogonal(double hidden_gain, double output_gain, std::mt19937_64& rng);

  int in_dim() const { return linears_.front()->in_dim(); }
  int out_dim() const { return linears_.back()->out_dim(); }
  const std::string& activation() const { return activation_; }
  // The Linear layers in order (owned by this Mlp).
  const std::vector<Linear*>& linear_layers() const { return linears_; }

 private:
  std::string activation_;
  std::vector<Linear*> linears_;
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
