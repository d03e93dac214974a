// The batched environment interface the PPO runner trains on (rsl_rl's VecEnv): the MuJoCo
// humanoid VecEnv implements it, and so do the small control tasks of the learning tests.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hmloco {

// Names of the per-episode tracking errors in EpisodeStats (and metrics.csv).
inline constexpr char kLinVelErrorStat[] = "error/lin_vel";
inline constexpr char kAngVelErrorStat[] = "error/ang_vel";

// Statistics of the episodes that ended since the last Clear(), for logging.
struct EpisodeStats {
  int episodes = 0;
  int terminations = 0;  // ended by a termination (a fall), not a time-out
  double return_sum = 0.0;
  double length_s_sum = 0.0;
  // Named per-episode quantities ("reward/track_lin_vel_xy_exp", "error/lin_vel", ...),
  // each summed over the ended episodes: mean = sums[i] / episodes.
  std::vector<std::string> names;
  std::vector<double> sums;
  // The slot of `name`, -1 when absent (a consumer finds a quantity by name, never by position).
  int Index(const std::string& name) const {
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return static_cast<int>(i);
    }
    return -1;
  }
  void Clear() {
    episodes = terminations = 0;
    return_sum = length_s_sum = 0.0;
    std::fill(sums.begin(), sums.end(), 0.0);
  }
};

class VecEnvInterface {
 public:
  virtual ~VecEnvInterface() = default;
  virtual int num_envs() const = 0;
  virtual int action_dim() const = 0;
  virtual int policy_obs_dim() const = 0;
  virtual int critic_obs_dim() const = 0;
  virtual double step_dt() const = 0;            // control period (s)
  virtual int max_episode_steps() const = 0;

  // Resets every env and fills the observations.
  virtual void Reset() = 0;
  // Advances every env one control step; ended envs are reset automatically and their
  // observations are the first of the new episode.
  virtual void Step(const Eigen::MatrixXf& actions) = 0;  // (action_dim x num_envs)

  virtual const Eigen::MatrixXf& policy_obs() const = 0;  // (policy_obs_dim x num_envs)
  virtual const Eigen::MatrixXf& critic_obs() const = 0;  // (critic_obs_dim x num_envs)
  virtual const Eigen::VectorXf& rewards() const = 0;     // (num_envs)
  virtual const Eigen::VectorXf& dones() const = 0;       // (num_envs) 1 if the episode ended
  virtual const Eigen::VectorXf& time_outs() const = 0;   // (num_envs) 1 if it ended by time-out

  virtual EpisodeStats& episode_stats() = 0;
  // Mean terrain level over envs (0 when there is no curriculum).
  virtual double mean_terrain_level() const { return 0.0; }
  // State that outlives episodes and belongs in a training checkpoint: each env's terrain
  // curriculum level (empty without a curriculum). SetCurriculumLevels applies from the next
  // Reset(), so a resumed run continues at the levels it had reached.
  virtual std::vector<int> CurriculumLevels() const { return {}; }
  virtual void SetCurriculumLevels(const std::vector<int>& levels) {}
  // Named values read once per iteration for the metrics (e.g. "level/stairs_up"); the names are
  // fixed for the env's lifetime and ReadGauges fills one value per name.
  virtual std::vector<std::string> gauge_names() const { return {}; }
  virtual void ReadGauges(std::vector<double>* values) const { values->clear(); }
};

}  // namespace hmloco
