#include "envs/sensors/ray_caster.h"

#include <algorithm>
#include <cmath>

namespace hmloco {
namespace {

// As mj_ray's visibility test: a geom (or its material) with alpha 0 is never hit.
bool VisibleToRays(const mjModel* m, int g) {
  const int mat = m->geom_matid[g];
  return mat >= 0 ? m->mat_rgba[4 * mat + 3] != 0 : m->geom_rgba[4 * g + 3] != 0;
}

// True if the body-frame point p lies inside the primitive geom g (its pose relative to its
// body) grown by `clearance`: for a convex shape, rays from an inside point hit the surface in
// both directions. Boxes and cylinders grow by clearance on every half-size (slightly more than a
// rounded offset at the corners, which only widens the housing).
bool ContainsPoint(const mjModel* m, int g, const mjtNum p[3], double clearance) {
  const int type = m->geom_type[g];
  if (type == mjGEOM_PLANE || type == mjGEOM_HFIELD || type == mjGEOM_MESH) return false;
  mjtNum mat[9];
  mju_quat2Mat(mat, m->geom_quat + 4 * g);
  mjtNum size[3];
  mju_copy3(size, m->geom_size + 3 * g);
  if (type == mjGEOM_SPHERE || type == mjGEOM_CAPSULE) {
    size[0] += clearance;  // capsule: radius only, the caps grow with it
  } else {
    for (mjtNum& s : size) s += clearance;
  }
  const mjtNum dir[3] = {0.267261, 0.534522, 0.801784};
  const mjtNum back[3] = {-dir[0], -dir[1], -dir[2]};
  return mju_rayGeom(m->geom_pos + 3 * g, mat, size, p, dir, type) >= 0 &&
         mju_rayGeom(m->geom_pos + 3 * g, mat, size, p, back, type) >= 0;
}

}  // namespace

RayCaster::RayCaster(const mjModel* m, std::shared_ptr<const TerrainGrid> terrain,
                     const SensorRayConfig& config, int mount_body,
                     const Eigen::Vector3d& origin_in_body, const std::string& prefix)
    : m_(m), terrain_(std::move(terrain)) {
  ValidateRayConfig(config, prefix);
  terrain_geom_ = mj_name2id(m, mjOBJ_GEOM, config.terrain_geom.c_str());
  if (terrain_geom_ < 0) {
    throw ConfigError(prefix + ".rays.terrain_geom",
                      "no geom named '" + config.terrain_geom + "' in the model");
  }
  if (!terrain_) throw ConfigError(prefix + ".rays.terrain_geom", "no terrain grid given");
  geomgroup_.fill(0);
  for (int group : config.robot_geom_groups) geomgroup_[group] = 1;
  const mjtNum p[3] = {origin_in_body.x(), origin_in_body.y(), origin_in_body.z()};
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0) continue;
    const int group = std::clamp(m->geom_group[g], 0, mjNGROUP - 1);
    if (!geomgroup_[group] || !VisibleToRays(m, g)) continue;
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD) continue;
    if (m->geom_bodyid[g] == mount_body && ContainsPoint(m, g, p, config.housing_clearance)) {
      excluded_geoms_.push_back(g);
      continue;
    }
    robot_geoms_.push_back(g);
  }
  mj_ray_body_exclude_ = excluded_geoms_.empty() ? -1 : mount_body;
  cones_.resize(robot_geoms_.size());
}

void RayCaster::BeginFrame(const mjData* d, const mjtNum origin[3], const mjtNum axis[3],
                           double min_angle, double max_angle) {
  d_ = d;
  mju_copy3(origin_, origin);
  num_active_ = 0;
  for (int g : robot_geoms_) {
    GeomCone& cone = cones_[num_active_];
    cone.id = g;
    cone.type = m_->geom_type[g];
    mjtNum c[3];
    mju_sub3(c, d->geom_xpos + 3 * g, origin);
    const double dist = mju_norm3(c);
    const double r = m_->geom_rbound[g];
    if (dist <= r) {
      cone.contains_origin = true;
      cone.near = 0.0;
      cone.cos_half = -1.0;
      cone.half = M_PI;
      ++num_active_;
      continue;
    }
    cone.contains_origin = false;
    for (int i = 0; i < 3; ++i) cone.axis[i] = c[i] / dist;
    const double half = std::asin(r / dist);
    cone.half = half;
    cone.cos_half = std::cos(half);
    cone.near = dist - r;
    const double polar = std::acos(std::clamp(mju_dot3(cone.axis, axis), -1.0, 1.0));
    if (polar + half < min_angle || polar - half > max_angle) continue;
    ++num_active_;
  }
}

double RayCaster::CastRobot(const mjtNum dir[3], double max_dist) const {
  double best = max_dist;
  bool hit = false;
  for (int k = 0; k < num_active_; ++k) {
    const GeomCone& cone = cones_[k];
    if (cone.near >= best) continue;
    if (!cone.contains_origin && mju_dot3(dir, cone.axis) < cone.cos_half) continue;
    const int g = cone.id;
    const mjtNum t = cone.type == mjGEOM_MESH
                         ? mj_rayMesh(m_, d_, g, origin_, dir)
                         : mju_rayGeom(d_->geom_xpos + 3 * g, d_->geom_xmat + 9 * g,
                                       m_->geom_size + 3 * g, origin_, dir, cone.type);
    if (t >= 0 && t <= best) {
      best = t;
      hit = true;
    }
  }
  return hit ? best : -1.0;
}

bool RayCaster::RobotNear(const mjtNum dir[3], double angle) const {
  for (int k = 0; k < num_active_; ++k) {
    const GeomCone& cone = cones_[k];
    if (cone.contains_origin || cone.half + angle >= M_PI) return true;
    if (mju_dot3(dir, cone.axis) >= std::cos(cone.half + angle)) return true;
  }
  return false;
}

double RayCaster::Cast(const mjtNum dir[3], double max_dist) const {
  const double robot = CastRobot(dir, max_dist);
  const double t = terrain_->Intersect(origin_, dir, robot >= 0 ? robot : max_dist);
  if (t >= 0) return t;
  return robot;
}

double RayCaster::CastMjRay(const mjtNum dir[3], double max_dist, int* geom_id) const {
  int geom = -1;
  const mjtNum t = mj_ray(m_, d_, origin_, dir, geomgroup_.data(), 1, mj_ray_body_exclude_, &geom);
  const bool hit = t >= 0 && t <= max_dist;
  if (geom_id) *geom_id = hit ? geom : -1;
  return hit ? t : -1.0;
}

}  // namespace hmloco
