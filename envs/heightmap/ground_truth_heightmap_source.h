// `ground_truth`: the exact terrain heights at the grid points (TerrainMap::Height, which equals
// the collision surface), for every env from its RobotState base position and yaw.
#pragma once

#include "envs/heightmap/heightmap_source.h"

namespace hmloco {

class GroundTruthHeightmapSource : public HeightmapSource {
 public:
  // Throws ConfigError("heightmap.clip", ...) for a non-positive clip.
  explicit GroundTruthHeightmapSource(const HeightmapContext& context);

  void Reset(int env) override {}
  void Compute(Eigen::Ref<Eigen::MatrixXd> out) override;

 private:
  HeightmapContext context_;
};

// Throws ConfigError naming the context's missing pointer or a non-positive heightmap.clip;
// shared by the sources that read the ground truth.
void ValidateGroundTruthContext(const HeightmapContext& context);

}  // namespace hmloco
