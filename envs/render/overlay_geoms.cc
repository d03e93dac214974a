#include "envs/render/overlay_geoms.h"

namespace hmloco {
namespace {

constexpr double kMinArrowLength = 1e-3;  // m

// The next free geom, initialized as a decor geom (no model object), or null when full.
mjvGeom* NextGeom(mjvScene* scene, int type, const mjtNum size[3], const mjtNum pos[3],
                  const Rgba& rgba) {
  if (scene->ngeom >= scene->maxgeom) return nullptr;
  mjvGeom* g = scene->geoms + scene->ngeom;
  mjv_initGeom(g, type, size, pos, nullptr, rgba.data());
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = -1;
  g->emission = 0.3f;  // stays visible in the shadow of the robot
  return g;
}

}  // namespace

bool AddArrow(mjvScene* scene, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double width,
              const Rgba& rgba) {
  if ((to - from).norm() < kMinArrowLength) return false;
  const mjtNum size[3] = {width, width, 1.0};
  mjvGeom* g = NextGeom(scene, mjGEOM_ARROW, size, from.data(), rgba);
  if (g == nullptr) return false;
  mjv_makeConnector(g, mjGEOM_ARROW, width, from.x(), from.y(), from.z(), to.x(), to.y(), to.z());
  ++scene->ngeom;
  return true;
}

int AddSpheres(mjvScene* scene, const Eigen::Ref<const Eigen::Matrix3Xd>& centers, double radius,
               const Rgba& rgba) {
  const mjtNum size[3] = {radius, radius, radius};
  int added = 0;
  for (Eigen::Index i = 0; i < centers.cols(); ++i) {
    const Eigen::Vector3d c = centers.col(i);
    if (NextGeom(scene, mjGEOM_SPHERE, size, c.data(), rgba) == nullptr) break;
    ++scene->ngeom;
    ++added;
  }
  return added;
}

}  // namespace hmloco
