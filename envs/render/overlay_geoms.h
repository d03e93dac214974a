// Decorative geoms appended to a MuJoCo abstract scene after mjv_updateScene: arrows (velocity
// vectors) and spheres (heightmap points). They are drawn but never collide and are not part of
// the model. Appending never reallocates: when the scene's geom buffer is full, nothing is added.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>

namespace hmloco {

using Rgba = std::array<float, 4>;

// An arrow from `from` to `to` (world frame, m) with shaft radius `width`. Returns false (and
// adds nothing) when the scene is full or the arrow is shorter than 1 mm.
bool AddArrow(mjvScene* scene, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double width,
              const Rgba& rgba);

// One sphere of `radius` per column of `centers` (3 x n, world frame). Returns how many were
// added (fewer than n only when the scene fills up).
int AddSpheres(mjvScene* scene, const Eigen::Ref<const Eigen::Matrix3Xd>& centers, double radius,
               const Rgba& rgba);

}  // namespace hmloco
