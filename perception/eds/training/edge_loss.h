// The edge-aware term of the stage-2 loss (eds.loss.edge_weight; docs/design.md "Beyond the paper":
// the pixel-wise MSE smooths stair edges). Chosen variant: L1 on the grid's finite differences,
//   E = mean over samples and neighbour pairs of |(p_a - p_b) - (t_a - t_b)|,
// pairs = x neighbours (ix, ix+1) and y neighbours (iy, iy+1) of the nx x ny grid (index
// iy * nx + ix), so a predicted step that is too small or misplaced costs linearly in its height
// error wherever the target jumps, and flat regions cost nothing extra. L1 (not L2) keeps the
// few edge pairs from being outweighed by many small slope errors.
//
// Templated on the scalar so the gradient test can run in double (hmloco_perception is float).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace hmloco::eds {

// pred, target: (nx*ny x N). Returns E; when grad is not null writes dE/dpred (resized), with
// sign(0) = 0.
template <typename Scalar>
double EdgeDifferenceL1Loss(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& pred,
                            const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& target,
                            int nx, int ny,
                            Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>* grad) {
  const Eigen::Index n = pred.cols();
  const long pairs = static_cast<long>(nx - 1) * ny + static_cast<long>(nx) * (ny - 1);
  if (grad != nullptr) grad->setZero(pred.rows(), n);
  if (pairs <= 0 || n == 0) return 0.0;
  const Scalar inv = static_cast<Scalar>(1.0 / (static_cast<double>(pairs) * n));
  double sum = 0.0;
  auto add_pair = [&](Eigen::Index c, int a, int b) {
    const Scalar d = (pred(a, c) - pred(b, c)) - (target(a, c) - target(b, c));
    sum += std::abs(static_cast<double>(d));
    if (grad != nullptr && d != 0) {
      const Scalar g = d > 0 ? inv : -inv;
      (*grad)(a, c) += g;
      (*grad)(b, c) -= g;
    }
  };
  for (Eigen::Index c = 0; c < n; ++c) {
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        const int i = iy * nx + ix;
        if (ix + 1 < nx) add_pair(c, i + 1, i);
        if (iy + 1 < ny) add_pair(c, i + nx, i);
      }
    }
  }
  return sum / (static_cast<double>(pairs) * n);
}

}  // namespace hmloco::eds

namespace hmloco::eds {

struct HeightmapLossValue {
  double total = 0, mse = 0, pixel = 0, edge = 0;  // mse: always, as a metric
};

// The pixel-wise term: the paper's MSE (the conditional mean: a stair edge the model is unsure
// of comes out as a ramp), or L1 (the conditional median: the edge stays a step, on one side or
// the other).
enum class PixelLoss { kMse, kL1 };

// The stage-2 objective: pixel term + edge_weight * EdgeDifferenceL1Loss; grad (when not null) =
// its derivative w.r.t. pred (resized), with sign(0) = 0 for L1. edge_weight 0 skips the edge
// term.
template <typename Scalar>
HeightmapLossValue HeightmapLoss(
    const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& pred,
    const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& target, int nx, int ny,
    double edge_weight, Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>* grad,
    PixelLoss pixel = PixelLoss::kMse) {
  using M = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  HeightmapLossValue v;
  const double count = static_cast<double>(pred.size());
  const double inv = 1.0 / std::max(count, 1.0);
  v.mse = count > 0 ? (pred - target).template cast<double>().squaredNorm() * inv : 0.0;
  if (pixel == PixelLoss::kMse) {
    v.pixel = v.mse;
    if (grad != nullptr) *grad = (pred - target) * static_cast<Scalar>(2.0 * inv);
  } else {
    v.pixel = count > 0 ? (pred - target).template cast<double>().cwiseAbs().sum() * inv : 0.0;
    if (grad != nullptr) {
      *grad = (pred - target).unaryExpr([](Scalar d) {
                return static_cast<Scalar>(d > 0 ? 1 : (d < 0 ? -1 : 0));
              }) * static_cast<Scalar>(inv);
    }
  }
  if (edge_weight > 0) {
    M edge_grad;
    v.edge = EdgeDifferenceL1Loss<Scalar>(pred, target, nx, ny, grad ? &edge_grad : nullptr);
    if (grad != nullptr) *grad += edge_grad * static_cast<Scalar>(edge_weight);
  }
  v.total = v.pixel + edge_weight * v.edge;
  return v;
}

}  // namespace hmloco::eds
