// `noisy`: the ground truth corrupted as a real elevation map would be (heightmap.noise):
// sampled at grid points displaced in the robot's plane (a per-episode shift drawn at Reset plus
// a per-step jitter: edges a few cm off), per-cell Gaussian noise, a per-episode constant offset
// drawn at Reset that drifts as a random walk every control step, outliers (uniform in
// +-outlier_scale, added) and dropouts (cells set to heightmap.missing_value), then clipped to
// +-clip. Each env has its own random stream seeded from context.seed + env, so values do not
// depend on the thread count; a noise left at 0 draws nothing.
#pragma once

#include <vector>

#include "envs/heightmap/heightmap_source.h"
#include "envs/terrain/uniform_rng.h"

namespace hmloco {

class NoisyHeightmapSource : public HeightmapSource {
 public:
  // Throws ConfigError("heightmap.noise.<field>", ...) for negative stds or probabilities
  // outside [0, 1].
  explicit NoisyHeightmapSource(const HeightmapContext& context);

  void Allocate(const HeightmapContext& context) override;
  void Reset(int env) override;
  void Compute(Eigen::Ref<Eigen::MatrixXd> out) override;

  double offset(int env) const { return offset_[env]; }  // current offset (m)
  // The episode's displacement of the grid, robot frame (m), without the per-step jitter.
  const Eigen::Vector2d& shift(int env) const { return shift_[env]; }

 private:
  HeightmapContext context_;
  HeightmapNoiseConfig noise_;
  std::vector<UniformRng> rng_;  // (num_envs)
  std::vector<double> offset_;   // (num_envs) m
  std::vector<Eigen::Vector2d> shift_;  // (num_envs) m, robot frame
};

}  // namespace hmloco
