// Evaluating a policy: the deterministic actor (action mean) on N envs, one episode each, so
// short (failed) episodes are not over-counted; per-episode rows and their summaries with 95 %
// intervals. Used by `hmloco eval` and `hmloco robustness`.
#pragma once

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "app/config/app_config.h"
#include "policy/actor_critic.h"
#include "rl/checkpoint.h"

namespace hmloco::app {

struct EpisodeRow {
  int env = 0;
  std::string terrain;  // terrain type of the env's column ("flat" on the plane)
  int level = 0;        // curriculum level the episode ran on
  int level_after = 0;  // after the curriculum's promote/demote
  double return_sum = 0, length_s = 0;
  double lin_err = 0, ang_err = 0;  // time-averaged tracking errors (m/s, rad/s)
  bool fell = false;         // ended by a termination
  bool off_terrain = false;  // walked off the tile grid (a truncation, not a fall)
  std::string ended_by;      // the termination term that ended it (envs/mdp/termination_terms.h)
  // The commanded planar speed |(vx, vy)| averaged over the episode (m/s): a robot that ends
  // near its spawn point was told to stand or walk slowly, or failed to walk.
  double command_speed = 0;
  // Where the episode ended, from its last live state: the base's horizontal distance from its
  // spawn point (the curriculum's D), and the terrain height under the base then minus one
  // second before (> 0 climbing, < 0 descending), and the same rise over the second before that
  // one: a fall takes most of its last second, so the earlier window tells a robot that was
  // walking down the steps from one that tumbled back down the steps it was climbing.
  double distance_m = 0, rise_last_s_m = 0, rise_second_before_m = 0;
};

// The policy's heightmap minus the ground truth, summed per grid cell over live steps: where in
// the robot-centric grid a noisy or EDS source errs (under the feet, ahead, at the sides).
// A mean error hides the rare large one a foot depends on (a box edge one cell off reads 15 cm
// wrong in that cell), so the share of errors beyond a third of a 15 cm riser is counted too.
constexpr double kLargeHeightmapErrorM = 0.05;

struct CellErrorSums {
  // (num_points) in grid order (envs/heightmap/heightmap_grid.h)
  Eigen::VectorXd abs_sum, sum;
  Eigen::VectorXd large;  // steps with |error| > kLargeHeightmapErrorM
  int64_t samples = 0;    // live steps added

  void Add(const Eigen::VectorXd& diff);
  Eigen::VectorXd MaeCm() const { return 100.0 * abs_sum / static_cast<double>(samples); }
  Eigen::VectorXd BiasCm() const { return 100.0 * sum / static_cast<double>(samples); }
  Eigen::VectorXd LargeErrorPercent() const {
    return 100.0 * large / static_cast<double>(samples);
  }
};

// The terrain height under each env's base over its last `capacity` live steps, a ring per env
// (entry 0 is the spawn's): how far the ground rose or fell before an episode ended.
class GroundHistory {
 public:
  // spawn_heights (num_envs): the first entry of each env.
  GroundHistory(int capacity, const Eigen::VectorXd& spawn_heights);
  void Push(int env, double height);
  // The height `back` entries before env's last one (the spawn's when fewer were written);
  // throws std::out_of_range when back is outside [0, capacity).
  double Back(int env, int back) const;

 private:
  Eigen::MatrixXd ring_;     // (capacity x num_envs)
  std::vector<int> written_;  // entries written per env, the spawn's included
};

struct PolicyEvaluation {
  std::vector<EpisodeRow> episodes;  // one per env
  double max_length_s = 0;
  std::string heightmap_source;      // empty for a blind policy
  // The policy's heightmap minus the ground truth over every live step, per cell, over all
  // episodes and per terrain type (no samples for a blind policy): what a noisy or EDS source
  // costs in the closed loop, and where in the grid.
  int grid_nx = 0, grid_ny = 0;
  CellErrorSums cells;
  std::map<std::string, CellErrorSums> cells_by_terrain;

  bool has_heightmap_error() const { return cells.samples > 0; }
  // Over every step and cell (each cell has the same steps, so the mean of the cells' figures).
  double HeightmapMaeCm() const { return cells.MaeCm().mean(); }
  double HeightmapBiasCm() const { return cells.BiasCm().mean(); }
};

// Runs config.env with num_envs = `episodes`. Throws std::runtime_error naming `checkpoint` when
// the policy (with its `contract`) does not fit the env (RequirePolicyFitsEnv).
PolicyEvaluation EvaluatePolicy(const AppConfig& config, ActorCritic& policy,
                                const rl::CheckpointContract& contract, int episodes,
                                const std::string& checkpoint);

// Rounded to `digits` significant digits: JSON shows what the episode count supports.
double Round(double v, int digits = 4);
// Wilson score interval of a proportion at 95 %.
std::pair<double, double> Wilson95(double successes, double n);
// {mean, ci95: [lo, hi]} (normal approximation, mean +- 1.96 s / sqrt(n)).
nlohmann::json MeanWithInterval(const std::vector<double>& values);
// episodes, fall_rate (+ ci95), off_terrain, lin / ang error, episode length, return, level.
nlohmann::json Summarize(const std::vector<const EpisodeRow*>& rows);
// Summarize over all rows and per terrain type: {"all": ..., "by_terrain": {type: ...}}.
nlohmann::json SummarizeByTerrain(const std::vector<EpisodeRow>& rows);
// The terrain as configured (mode, types, difficulty ranges, curriculum).
nlohmann::json TerrainJson(const TerrainConfig& terrain);

}  // namespace hmloco::app
