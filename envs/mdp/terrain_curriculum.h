// The terrain curriculum: after an episode, promote a robot that walked more than half a tile,
// demote one that walked less than terrain.demote_fraction (a half) of |command| x episode
// length; robots promoted past the top level go to a random level. Columns (terrain types) are
// fixed per env: env % num_types, or interleaved in the ratios of terrain.type_shares.
#pragma once

#include <vector>

#include "envs/random.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {

class TerrainCurriculum {
 public:
  // The envs are envs [first_env, + num_envs) of a job: columns follow the job index.
  TerrainCurriculum(const TerrainMap& terrain, const TerrainConfig& config, int num_envs,
                    int first_env = 0);

  int level(int env) const { return levels_[env]; }
  int column(int env) const { return columns_[env]; }
  // Initial level, drawn from 0..max_init_level with env's rng.
  void Init(int env, Rng* rng);
  // A level carried over from a checkpoint, clamped to the map's levels.
  void SetLevel(int env, int level);
  bool enabled() const { return enabled_; }
  // Updates env's level from the distance walked and the commanded speed of its last episode.
  void Update(int env, double distance, double command_speed, double episode_length_s, Rng* rng);
  double MeanLevel() const;
  // Mean level of the envs on terrain column `column` (0 when none is).
  double MeanLevel(int column) const;

 private:
  const TerrainMap& terrain_;
  bool enabled_;
  int max_init_level_;
  double demote_fraction_;
  std::vector<int> levels_, columns_;  // (num_envs)
};

}  // namespace hmloco
