// WarpHeightmap against analytic oracles: bilinear resampling reproduces an affine ground exactly,
// so a held map of a tilted plane, warped to any nearby pose, must equal the plane sampled at that
// pose; a shift of exactly one cell moves the rows by one; beyond the grid the edge value holds.
#include "envs/heightmap/heightmap_warp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace hmloco {
namespace {

HeightmapGrid DefaultGrid() {  // 15 x 11 points, 0.07 m, centred 0.2 m ahead
  return HeightmapGrid::FromConfig(HeightmapConfig{});
}

// World point of grid point i with the base at `pose`.
Eigen::Vector2d World(const HeightmapGrid& g, int i, const PlanarPose& pose) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const Eigen::Vector2d p = g.points.col(i);
  return pose.xy + Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y());
}

double Plane(const Eigen::Vector2d& w) { return 0.3 * w.x() - 0.2 * w.y() + 0.05; }

std::vector<float> HeldPlane(const HeightmapGrid& g, const PlanarPose& pose) {
  std::vector<float> held(g.num_points());
  for (int i = 0; i < g.num_points(); ++i) held[i] = static_cast<float>(Plane(World(g, i, pose)));
  return held;
}

TEST(HeightmapWarp, TheSamePoseCopiesTheHeldMapExactly) {
  const HeightmapGrid g = DefaultGrid();
  const PlanarPose pose{{1.5, -2.0}, 0.7};
  const std::vector<float> held = HeldPlane(g, pose);
  std::vector<double> out(g.num_points());
  WarpHeightmap(g, held.data(), pose, pose, out.data());
  for (int i = 0; i < g.num_points(); ++i) EXPECT_EQ(out[i], static_cast<double>(held[i]));
}

TEST(HeightmapWarp, AnAffineGroundIsReproducedWhereverTheNewGridSeesTheOld) {
  const HeightmapGrid g = DefaultGrid();
  const PlanarPose from{{1.5, -2.0}, 0.7};
  const std::vector<float> held = HeldPlane(g, from);
  // A held step's motion: a few cm forward and sideways, a turn of a few degrees.
  for (const PlanarPose& to : {PlanarPose{{1.53, -1.98}, 0.7}, PlanarPose{{1.55, -1.97}, 0.78},
                               PlanarPose{{1.46, -2.01}, 0.62}}) {
    std::vector<double> out(g.num_points());
    WarpHeightmap(g, held.data(), from, to, out.data());
    const double c = std::cos(from.yaw), s = std::sin(from.yaw);
    int inside = 0;
    for (int i = 0; i < g.num_points(); ++i) {
      // Where the point lies in the held grid's frame; only points inside it are exact.
      const Eigen::Vector2d d = World(g, i, to) - from.xy;
      const double fx = c * d.x() + s * d.y(), fy = -s * d.x() + c * d.y();
      const double half_x = 0.5 * g.length, half_y = 0.5 * g.width;
      if (std::abs(fx - g.offset_x) > half_x || std::abs(fy) > half_y) continue;
      EXPECT_NEAR(out[i], Plane(World(g, i, to)), 1e-6) << "point " << i;
      ++inside;
    }
    EXPECT_GT(inside, g.num_points() / 2);
  }
}

TEST(HeightmapWarp, OneCellForwardMovesTheRowsAndKeepsTheFrontEdge) {
  const HeightmapGrid g = DefaultGrid();
  std::vector<float> held(g.num_points());
  for (int i = 0; i < g.num_points(); ++i) held[i] = static_cast<float>(std::sin(1.7 * i));
  const PlanarPose from{{0.0, 0.0}, M_PI / 2};  // facing +y: forward is world +y
  const PlanarPose to{{0.0, g.resolution}, M_PI / 2};
  std::vector<double> out(g.num_points());
  WarpHeightmap(g, held.data(), from, to, out.data());
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      // Point ix now sees what point ix + 1 saw; the front row had nothing ahead of it.
      const int seen = std::min(ix + 1, g.nx - 1);
      EXPECT_NEAR(out[iy * g.nx + ix], held[iy * g.nx + seen], 1e-6) << ix << ", " << iy;
    }
  }
}

}  // namespace
}  // namespace hmloco
