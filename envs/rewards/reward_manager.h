// Builds the configured terms, skips zero weights, computes weight * term * dt per env and keeps
// per-term episode sums for logging.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "envs/rewards/reward_term.h"

namespace hmloco {

class RewardManager {
 public:
  // Throws ConfigError("rewards.<name>", ...) for unknown names or bad parameters.
  RewardManager(const std::vector<RewardTermConfig>& configs, const RewardSetup& setup);

  void Allocate(int num_envs);
  // Total reward of env `env` for one control step of length dt; adds each weighted term to the
  // episode sums. Thread-safe for distinct envs.
  double Compute(int env, const RobotState& state, double dt);
  // Zeroes env's episode sums (call after reading them at episode end).
  void ResetEpisode(int env);

  int num_terms() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }    // active terms only
  const std::vector<double>& weights() const { return weights_; }
  const Eigen::MatrixXd& episode_sums() const { return episode_sums_; }  // (num_terms x num_envs)

 private:
  std::vector<std::string> names_;
  std::vector<double> weights_;
  std::vector<std::unique_ptr<RewardTerm>> terms_;
  Eigen::MatrixXd episode_sums_;  // (num_terms x num_envs)
};

}  // namespace hmloco
