// Heightmap sources share one interface and one registry, so `heightmap.source` in YAML picks
// ground truth, noisy or (perception/) the EDS without the env knowing which.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "envs/heightmap/heightmap_grid.h"
#include "envs/robot_state.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {

// Everything a source may read for a batch of envs. Pointers stay valid for the env's lifetime.
struct HeightmapContext {
  const mjModel* model = nullptr;
  const std::vector<mjData*>* data = nullptr;            // one per env
  const std::vector<RobotState>* states = nullptr;       // one per env
  const TerrainMap* terrain = nullptr;
  const HeightmapGrid* grid = nullptr;
  const HeightmapConfig* config = nullptr;
  int num_envs = 0;
  unsigned seed = 0;
  double step_dt = 0.02;
  int threads = 1;  // OpenMP threads for per-env loops (the env's thread count)
};

// Writes the exact terrain heights at the grid points of one env into `out` (num_points),
// as documented in HeightmapConfig: height - base_z + base_offset, clipped to +-clip.
void SampleGroundTruthHeightmap(const TerrainMap& terrain, const HeightmapGrid& grid,
                                const HeightmapConfig& config, const Eigen::Vector3d& base_pos,
                                double base_yaw, double* out);

class HeightmapSource {
 public:
  virtual ~HeightmapSource() = default;
  // Called once after construction, before any Reset/Compute.
  virtual void Allocate(const HeightmapContext& context) {}
  // Env `env` starts a new episode (called from the env's worker thread; must only touch that
  // env's state).
  virtual void Reset(int env) = 0;
  // Fills out (num_points x num_envs) for all envs after a control step.
  virtual void Compute(Eigen::Ref<Eigen::MatrixXd> out) = 0;
};

using HeightmapSourceFactory =
    std::function<std::unique_ptr<HeightmapSource>(const HeightmapContext& context)>;

// Name -> factory. ground_truth and noisy are registered by envs/; perception/ adds eds through
// RegisterHeightmapSource before the env is built.
std::map<std::string, HeightmapSourceFactory>& HeightmapSourceRegistry();
void RegisterHeightmapSource(const std::string& name, HeightmapSourceFactory factory);
// Throws ConfigError("heightmap.source", ...) listing the known names.
std::unique_ptr<HeightmapSource> MakeHeightmapSource(const std::string& name,
                                                     const HeightmapContext& context);

}  // namespace hmloco
