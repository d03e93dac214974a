// What moves the robots while the perception dataset records: the scripted kinematic walk here,
// or a policy stepping the VecEnv (app/commands/dataset.cc). The recorder captures each env's
// sensors between Advance calls and asks the driver for the base kinematics.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "envs/env_config.h"
#include "envs/random.h"
#include "envs/scene.h"
#include "envs/terrain/terrain_map.h"
#include "perception/dataset/dataset_config.h"
#include "perception/dataset/scripted_walk.h"
#include "perception/dataset/state_features.h"

namespace hmloco {

class MotionDriver {
 public:
  virtual ~MotionDriver() = default;
  virtual int num_envs() const = 0;
  virtual const mjModel* model() const = 0;
  virtual const TerrainMap& terrain() const = 0;
  // Poses up to date for the sensors.
  virtual const mjData* data(int env) const = 0;
  virtual BaseKinematics Base(int env) const = 0;
  // Advances every env by one sensor frame (1 / frame_rate s).
  virtual void Advance() = 0;
  // Whether env's motion jumped during the last Advance (an episode reset): its sequence restarts.
  virtual bool Broken(int env) const = 0;
  // env's sequence was written: start its next one (the scripted walk respawns elsewhere).
  virtual void NextSequence(int env) = 0;
};

// Whole control steps per sensor frame; ConfigError("dataset.frame_rate") if not whole.
int ControlStepsPerFrame(double frame_rate, double step_dt);

// The scripted walk on its own model and terrain (built from env's robot, sim and terrain
// configs): num_envs walks, each sequence on the next tile of a seeded shuffle of every
// (level, type) tile, spawning at a random point at least tile_margin inside it with a random
// heading.
class ScriptedDriver : public MotionDriver {
 public:
  ScriptedDriver(const EnvConfig& env, const DatasetConfig& config);

  int num_envs() const override { return static_cast<int>(data_.size()); }
  const mjModel* model() const override { return model_.get(); }
  const TerrainMap& terrain() const override { return *terrain_; }
  const mjData* data(int env) const override { return data_[env].get(); }
  BaseKinematics Base(int env) const override { return walks_[env]->base(); }
  void Advance() override;
  bool Broken(int env) const override { return false; }
  void NextSequence(int env) override;

  const ScriptedWalk& walk(int env) const { return *walks_[env]; }
  // The tile (level, column) env's current sequence spawned on.
  int level(int env) const { return tiles_[env].first; }
  int column(int env) const { return tiles_[env].second; }

 private:
  void Spawn(int env);

  DatasetConfig config_;
  int steps_per_frame_ = 1;
  std::unique_ptr<TerrainMap> terrain_;
  MjModelPtr model_;
  std::vector<MjDataPtr> data_;                       // (num_envs)
  std::vector<std::unique_ptr<ScriptedWalk>> walks_;  // (num_envs)
  std::vector<Rng> rngs_;                             // (num_envs) seed + env
  std::vector<std::pair<int, int>> tile_order_;       // (levels * types) shuffled
  size_t next_tile_ = 0;
  Rng tile_rng_;
  std::vector<std::pair<int, int>> tiles_;  // (num_envs) current (level, column)
};

}  // namespace hmloco
