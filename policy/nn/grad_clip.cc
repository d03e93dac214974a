#include "policy/nn/grad_clip.h"

#include <cmath>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

double GradNorm(const std::vector<Param>& params) {
  double sum_sq = 0.0;
  for (const Param& p : params) sum_sq += static_cast<double>(p.grad->squaredNorm());
  return std::sqrt(sum_sq);
}

double ClipGradNorm(std::vector<Param>& params, double max_norm) {
  const double norm = GradNorm(params);
  const double coef = max_norm / (norm + 1e-6);
  if (coef < 1.0) {
    for (Param& p : params) *p.grad *= static_cast<Scalar>(coef);
  }
  return norm;
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
