// Casts a sensor's rays from one origin against the terrain (TerrainGrid: its own grid walk) and
// the robot's own geoms (mju_rayGeom / mj_rayMesh on the few geoms whose bounding sphere the ray
// can touch). Also casts the same rays with plain mj_ray against the whole scene, the baseline
// the benchmark compares against. All names are resolved and buffers sized at construction.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "envs/sensors/sensor_config.h"
#include "envs/sensors/terrain_grid.h"

namespace hmloco {

class RayCaster {
 public:
  // Robot geoms: geoms not of the world body, in one of config.robot_geom_groups, visible to
  // mj_ray (alpha > 0), excluding those of `mount_body` within config.housing_clearance of
  // `origin_in_body` (the sensor's housing). Throws ConfigError(prefix + ".rays.terrain_geom",
  // ...) if the terrain geom is missing. `terrain` must outlive the caster and describe m's terrain
  // geom.
  RayCaster(const mjModel* m, std::shared_ptr<const TerrainGrid> terrain,
            const SensorRayConfig& config, int mount_body, const Eigen::Vector3d& origin_in_body,
            const std::string& prefix);

  // Per frame: the origin and the robot geoms' poses from d (kept until the next BeginFrame).
  // Rays of this frame lie within polar angles [min_angle, max_angle] (rad) of the unit `axis`;
  // robot geoms entirely outside are skipped for the whole frame.
  void BeginFrame(const mjData* d, const mjtNum origin[3], const mjtNum axis[3], double min_angle,
                  double max_angle);

  // Distance to the nearest hit along the unit direction `dir` within max_dist, or -1.
  double Cast(const mjtNum dir[3], double max_dist) const;
  // The same against the robot's geoms only (the terrain drawn otherwise, e.g. rasterized).
  double CastRobot(const mjtNum dir[3], double max_dist) const;
  // False when no ray within `angle` (rad) of the unit direction `dir` can meet a robot geom this
  // frame (none of the geoms' bounding cones reaches it): CastRobot then returns -1 for all.
  bool RobotNear(const mjtNum dir[3], double angle) const;
  const TerrainGrid& terrain() const { return *terrain_; }
  // The same with mj_ray over the whole scene (same geom groups; bodyexclude = the mount body when
  // housing geoms are excluded, else -1), for the benchmark and the agreement tests.
  // geom_id (optional) receives mj_ray's hit geom, -1 for none.
  double CastMjRay(const mjtNum dir[3], double max_dist, int* geom_id = nullptr) const;

  int terrain_geom() const { return terrain_geom_; }
  const std::vector<int>& robot_geoms() const { return robot_geoms_; }
  const std::vector<int>& excluded_geoms() const { return excluded_geoms_; }

 private:
  struct GeomCone {  // a robot geom's bounding sphere seen from the origin
    int id = -1;
    int type = 0;
    bool contains_origin = false;
    double axis[3] = {0, 0, 0};  // unit direction to the sphere centre
    double cos_half = 1.0;       // cos of the sphere's angular radius
    double half = 0.0;           // the angular radius (rad)
    double near = 0.0;           // distance to the sphere (lower bound on any hit)
  };

  const mjModel* m_ = nullptr;
  const mjData* d_ = nullptr;
  std::shared_ptr<const TerrainGrid> terrain_;
  int terrain_geom_ = -1;
  int mj_ray_body_exclude_ = -1;
  std::array<mjtByte, mjNGROUP> geomgroup_{};
  std::vector<int> robot_geoms_;
  std::vector<int> excluded_geoms_;
  std::vector<GeomCone> cones_;  // (robot_geoms) this frame's candidates, first num_active_
  int num_active_ = 0;
  mjtNum origin_[3] = {0, 0, 0};
};

}  // namespace hmloco
