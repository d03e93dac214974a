// Weight initialization. The PPO recipe (rsl_rl, Stable-Baselines3) is orthogonal weights with
// a gain and zero biases: sqrt(2) for hidden layers, 0.01 for the policy output, 1.0 for the
// value output. Linear's constructor keeps PyTorch's default U(-1/sqrt(in), 1/sqrt(in)).
// Everything draws from the given rng only, so a seed fixes the weights.
#pragma once

#include <random>

#include "policy/nn/linear.h"
#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

// Fills w (rows x cols) with gain times a random matrix with orthonormal rows (rows <= cols) or
// orthonormal columns (rows > cols): the Q factor (Householder QR) of a standard Gaussian
// matrix, with signs fixed by diag(R) so that Q is uniformly (Haar) distributed, as in
// torch.nn.init.orthogonal_.
void FillOrthogonal(Matrix& w, double gain, std::mt19937_64& rng);

// Orthogonal weight with the gain, zero bias.
void InitOrthogonal(Linear& layer, double gain, std::mt19937_64& rng);

// Fills m with U(-bound, bound).
void FillUniform(Matrix& m, double bound, std::mt19937_64& rng);

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
