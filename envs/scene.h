// Builds the one shared mjModel: the robot MJCF plus the terrain (a plane, or a heightfield
// filled from TerrainMap) and the solver options of SimConfig. The only place that composes MJCF.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "envs/env_config.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Resolves a repository-relative path (assets/..., configs/...) to an absolute one; absolute
// paths and paths that exist relative to the working directory are returned unchanged.
std::string ResolveRepoPath(const std::string& path);

// Throws ConfigError("robot.mjcf", ...) with MuJoCo's message if the model does not load.
// The terrain geom is named "terrain", is in geom group 0, and is the only world geom.
MjModelPtr BuildSceneModel(const RobotConfig& robot, const SimConfig& sim,
                           const TerrainMap& terrain);

// The same scene for drawing only, its heightfield cut to a window of window_nrow x window_ncol
// cells at the map's resolution (at most the map's) and left at zero: envs/render/terrain_window.h
// fills it around the robot and moves it. Bodies, joints and geoms are those of BuildSceneModel,
// so the physics model's mjData draws with it.
MjModelPtr BuildWindowSceneModel(const RobotConfig& robot, const SimConfig& sim,
                                 const TerrainMap& terrain, int window_nrow, int window_ncol);
// The heightfield's elevation range (m): data in [0, 1] map to [min_height, min_height + it].
double HeightfieldElevation(const TerrainMap& terrain);

}  // namespace hmloco
