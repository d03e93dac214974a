// An analytic sphere-heightfield collision for MuJoCo 2.2.2's collision table
// (mjCOLLISIONFUNC[mjGEOM_HFIELD][mjGEOM_SPHERE]). MuJoCo's own function builds a triangular
// prism per heightfield triangle under the sphere and runs the general convex penetration
// solver (MPR) on each; the feet of the robot are spheres, so on the terrain curriculum that is
// most of the physics. Here each triangle's closest point to the sphere centre is found in
// closed form (the same triangulation: cell (r, c) split along the diagonal (r, c)-(r+1, c+1)),
// and one contact per distinct touching face is returned, deepest first.
//
// The table is process-wide: Install affects every model of the process. It is opt-in
// (sim.analytic_sphere_hfield) until a policy trained with it has been compared with one trained
// with MuJoCo's collision; tests/envs/sphere_heightfield_collision_test.cc checks it against
// MuJoCo's contacts.
#pragma once

#include <mujoco/mujoco.h>

namespace hmloco {

// mjfCollision: g1 is the heightfield geom, g2 the sphere (the table's order).
int SphereHeightfieldCollision(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2,
                               mjtNum margin);

// Sets (analytic = true) or restores (false) the table entry; idempotent, not thread-safe against
// a concurrent mj_step (call it before stepping).
void InstallSphereHeightfieldCollision(bool analytic);

}  // namespace hmloco
