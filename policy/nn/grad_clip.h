// Global gradient-norm clipping (torch.nn.utils.clip_grad_norm_).
#pragma once

#include <vector>

#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

// The L2 norm of all gradients together (accumulated in double), before clipping. When it
// exceeds max_norm, every gradient is scaled by max_norm / (norm + 1e-6).
double ClipGradNorm(std::vector<Param>& params, double max_norm);

// The global L2 norm of the gradients, without changing them.
double GradNorm(const std::vector<Param>& params);

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
