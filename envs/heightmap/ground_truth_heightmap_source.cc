#include "envs/heightmap/ground_truth_heightmap_source.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hmloco {

void SampleGroundTruthHeightmap(const TerrainMap& terrain, const HeightmapGrid& grid,
                                const HeightmapConfig& config, const Eigen::Vector3d& base_pos,
                                double base_yaw, double* out) {
  const double c = std::cos(base_yaw), s = std::sin(base_yaw);
  const double bias = config.base_offset - base_pos.z();
  const double clip = config.clip;
  const double* p = grid.points.data();  // (2 x num_points), column-major
  const int n = grid.num_points();
  for (int i = 0; i < n; ++i) {
    const double lx = p[2 * i], ly = p[2 * i + 1];
    const double h = terrain.Height(base_pos.x() + c * lx - s * ly, base_pos.y() + s * lx + c * ly);
    out[i] = std::clamp(h + bias, -clip, clip);
  }
}

void ValidateGroundTruthContext(const HeightmapContext& context) {
  if (!context.terrain || !context.grid || !context.config || !context.states) {
    throw ConfigError("heightmap.source",
                      "the heightmap context lacks terrain, grid, config or states");
  }
  if (static_cast<int>(context.states->size()) < context.num_envs) {
    throw ConfigError("heightmap.source", "fewer robot states than envs in the heightmap context");
  }
  if (!(context.config->clip > 0.0)) {
    std::ostringstream s;
    s << "must be > 0, got " << context.config->clip;
    throw ConfigError("heightmap.clip", s.str());
  }
}

GroundTruthHeightmapSource::GroundTruthHeightmapSource(const HeightmapContext& context)
    : context_(context) {
  ValidateGroundTruthContext(context_);
}

void GroundTruthHeightmapSource::Compute(Eigen::Ref<Eigen::MatrixXd> out) {
  const std::vector<RobotState>& states = *context_.states;
  const Eigen::Index stride = out.outerStride();
  double* base = out.data();
#pragma omp parallel for schedule(static) num_threads(std::max(1, context_.threads))
  for (int env = 0; env < context_.num_envs; ++env) {
    SampleGroundTruthHeightmap(*context_.terrain, *context_.grid, *context_.config,
                               states[env].base_pos_w, states[env].base_yaw, base + env * stride);
  }
}

}  // namespace hmloco
