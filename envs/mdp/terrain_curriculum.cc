#include "envs/mdp/terrain_curriculum.h"

#include <algorithm>
#include <numeric>

namespace hmloco {

TerrainCurriculum::TerrainCurriculum(const TerrainMap& terrain, const TerrainConfig& config,
                                     int num_envs, int first_env)
    : terrain_(terrain),
      enabled_(config.curriculum && !terrain.is_plane()),
      max_init_level_(std::clamp(config.max_init_level, 0, terrain.num_levels() - 1)),
      demote_fraction_(config.demote_fraction),
      levels_(num_envs, 0),
      columns_(num_envs, 0) {
  if (config.max_init_level < 0) {
    throw ConfigError("terrain.max_init_level", "must be >= 0");
  }
  if (!(config.demote_fraction >= 0.0 && config.demote_fraction <= 1.0)) {
    throw ConfigError("terrain.demote_fraction", "must be in [0, 1]");
  }
  const int num_types = std::max(1, terrain.num_types());
  std::vector<int> shares = config.type_shares;
  if (static_cast<int>(shares.size()) != num_types) shares.assign(num_types, 1);
  const double total = std::accumulate(shares.begin(), shares.end(), 0.0);
  // Env i goes to the column furthest below its quota share * (i + 1) / total (the lowest
  // column on ties), which interleaves the types; equal shares give column i % num_types.
  std::vector<int> count(num_types, 0);
  for (int i = 0; i < first_env + num_envs; ++i) {
    int best = 0;
    double best_deficit = -1e300;
    for (int c = 0; c < num_types; ++c) {
      const double deficit = shares[c] * (i + 1) / total - count[c];
      if (shares[c] > 0 && deficit > best_deficit + 1e-12) {
        best = c;
        best_deficit = deficit;
      }
    }
    if (i >= first_env) columns_[i - first_env] = best;
    ++count[best];
  }
}

void TerrainCurriculum::Init(int env, Rng* rng) {
  if (terrain_.is_plane()) return;
  levels_[env] = enabled_ ? rng->UniformInt(max_init_level_ + 1)
                          : rng->UniformInt(terrain_.num_levels());
}

void TerrainCurriculum::SetLevel(int env, int level) {
  levels_[env] = std::clamp(level, 0, terrain_.num_levels() - 1);
}

void TerrainCurriculum::Update(int env, double distance, double command_speed,
                               double episode_length_s, Rng* rng) {
  if (!enabled_) return;
  const bool up = distance > 0.5 * terrain_.tile_size();
  const bool down = !up && distance < demote_fraction_ * command_speed * episode_length_s;
  int level = levels_[env] + (up ? 1 : 0) - (down ? 1 : 0);
  if (level >= terrain_.num_levels()) level = rng->UniformInt(terrain_.num_levels());
  levels_[env] = std::max(0, level);
}

double TerrainCurriculum::MeanLevel() const {
  if (levels_.empty()) return 0.0;
  double sum = 0.0;
  for (int l : levels_) sum += l;
  return sum / levels_.size();
}

double TerrainCurriculum::MeanLevel(int column) const {
  double sum = 0.0;
  int count = 0;
  for (size_t i = 0; i < levels_.size(); ++i) {
    if (columns_[i] != column) continue;
    sum += levels_[i];
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

}  // namespace hmloco
