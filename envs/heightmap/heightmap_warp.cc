#include "envs/heightmap/heightmap_warp.h"

#include <algorithm>
#include <cmath>

namespace hmloco {
namespace {

// The two neighbouring indices of fractional index f on an axis of n points, clamped to the
// axis, and the weight t of the upper one.
struct Cell {
  int lo, hi;
  double t;
};
Cell Locate(double f, int n) {
  f = std::clamp(f, 0.0, n - 1.0);
  const int lo = std::min(static_cast<int>(f), std::max(n - 2, 0));
  const int hi = std::min(lo + 1, n - 1);
  return {lo, hi, hi > lo ? f - lo : 0.0};
}

}  // namespace

void WarpHeightmap(const HeightmapGrid& grid, const float* held, const PlanarPose& from,
                   const PlanarPose& to, double* out) {
  const int n = grid.num_points();
  if (from.xy == to.xy && from.yaw == to.yaw) {
    std::copy(held, held + n, out);
    return;
  }
  // A point p of the grid at `to` lies at from-frame R(from)^T (to.xy - from.xy + R(to) p):
  // one rotation by to.yaw - from.yaw and one shift.
  const double dyaw = to.yaw - from.yaw, c = std::cos(dyaw), s = std::sin(dyaw);
  const double cf = std::cos(from.yaw), sf = std::sin(from.yaw);
  const Eigen::Vector2d d = to.xy - from.xy;
  const double tx = cf * d.x() + sf * d.y(), ty = -sf * d.x() + cf * d.y();
  // Fractional grid index of a from-frame point: point (ix, iy) sits at
  // (offset_x + (ix - (nx - 1) / 2) res, (iy - (ny - 1) / 2) res).
  const double x0 = grid.offset_x - 0.5 * (grid.nx - 1) * grid.resolution;
  const double y0 = -0.5 * (grid.ny - 1) * grid.resolution;
  const double inv = 1.0 / grid.resolution;
  const double* p = grid.points.data();  // (2 x n), column-major
  for (int i = 0; i < n; ++i) {
    const double lx = p[2 * i], ly = p[2 * i + 1];
    const Cell x = Locate((c * lx - s * ly + tx - x0) * inv, grid.nx);
    const Cell y = Locate((s * lx + c * ly + ty - y0) * inv, grid.ny);
    const auto h = [&](int ix, int iy) { return static_cast<double>(held[iy * grid.nx + ix]); };
    out[i] = (1 - y.t) * ((1 - x.t) * h(x.lo, y.lo) + x.t * h(x.hi, y.lo)) +
             y.t * ((1 - x.t) * h(x.lo, y.hi) + x.t * h(x.hi, y.hi));
  }
}

}  // namespace hmloco
