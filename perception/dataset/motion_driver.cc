#include "perception/dataset/motion_driver.h"

#include <cmath>

namespace hmloco {

int ControlStepsPerFrame(double frame_rate, double step_dt) {
  const double steps = 1.0 / (frame_rate * step_dt);
  const long rounded = std::lround(steps);
  if (rounded < 1 || std::abs(steps - rounded) > 1e-6) {
    throw ConfigError("dataset.frame_rate",
                      std::to_string(frame_rate) + " Hz is not a whole number of " +
                          std::to_string(step_dt) + " s control steps");
  }
  return static_cast<int>(rounded);
}

ScriptedDriver::ScriptedDriver(const EnvConfig& env, const DatasetConfig& config)
    : config_(config), tile_rng_(config.seed ^ 0x9e3779b97f4a7c15ull) {
  ValidateDatasetConfig(config);
  const double step_dt = env.sim.dt * env.sim.decimation;
  steps_per_frame_ = ControlStepsPerFrame(config.frame_rate, step_dt);
  terrain_ = std::make_unique<TerrainMap>(env.terrain);
  model_ = BuildSceneModel(env.robot, env.sim, *terrain_);
  for (int l = 0; l < terrain_->num_levels(); ++l) {
    for (int t = 0; t < terrain_->num_types(); ++t) tile_order_.emplace_back(l, t);
  }
  const int n = env.num_envs;
  tiles_.resize(n);
  for (int e = 0; e < n; ++e) {
    data_.emplace_back(mj_makeData(model_.get()));
    walks_.push_back(
        std::make_unique<ScriptedWalk>(model_.get(), env.robot, config.walk, *terrain_, step_dt));
    rngs_.emplace_back(static_cast<uint64_t>(config.seed) + e);
  }
  for (int e = 0; e < n; ++e) Spawn(e);
}

void ScriptedDriver::Spawn(int env) {
  if (next_tile_ == 0) {  // a new pass over every tile, in a new order
    for (size_t i = tile_order_.size() - 1; i > 0; --i) {
      std::swap(tile_order_[i], tile_order_[tile_rng_.UniformInt(static_cast<int>(i) + 1)]);
    }
  }
  tiles_[env] = tile_order_[next_tile_];
  next_tile_ = (next_tile_ + 1) % tile_order_.size();
  Rng& rng = rngs_[env];
  const Eigen::Vector2d center = terrain_->TileCenter(tiles_[env].first, tiles_[env].second);
  const double half = 0.5 * terrain_->tile_size();
  const double spread = std::max(0.0, half - config_.walk.tile_margin);
  const Eigen::Vector2d xy = center + Eigen::Vector2d(rng.Uniform(-spread, spread),
                                                      rng.Uniform(-spread, spread));
  walks_[env]->Reset(xy, rng.Uniform(-M_PI, M_PI), center, half, rng, data_[env].get());
  UpdatePoses(model_.get(), data_[env].get());
}

void ScriptedDriver::Advance() {
  for (int e = 0; e < num_envs(); ++e) {
    for (int s = 0; s < steps_per_frame_; ++s) walks_[e]->Step(rngs_[e], data_[e].get());
    UpdatePoses(model_.get(), data_[e].get());
  }
}

void ScriptedDriver::NextSequence(int env) { Spawn(env); }

}  // namespace hmloco
