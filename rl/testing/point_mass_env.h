// A batched 2-D point mass that must reach a random target: the small control task of the PPO
// learning test and of CPU-only benchmarks. Written as a VecEnvInterface like the humanoid env.
//   state: position p, velocity v (2 each); action a in [-1, 1]^2 (clipped) is an acceleration
//   command: v += dt (gain a - damping v), p += dt v, p clamped to the arena (the wall stops
//   that velocity component).
//   reward: -|target - p| after the step. Episodes end only by time-out (max_episode_steps).
//   policy obs: target - p, v (4); critic obs: target - p, v, p (6).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "envs/vec_env_interface.h"

namespace hmloco::rl::testing {

struct PointMassConfig {
  int num_envs = 64;
  double dt = 0.1;
  int max_episode_steps = 50;
  double gain = 4.0;     // acceleration per unit action (m/s^2)
  double damping = 1.0;  // 1/s
  double arena = 2.0;    // |p_i| <= arena
  double spawn = 1.0;    // start and target uniform in [-spawn, spawn]^2
  // Start each env at a random point of its first episode, so that time-outs are staggered
  // (rsl_rl's init_at_random_ep_len).
  bool random_initial_episode_length = true;
  uint64_t seed = 0;  // env i draws from a generator seeded seed + i
};

class PointMassEnv : public VecEnvInterface {
 public:
  explicit PointMassEnv(const PointMassConfig& config);

  int num_envs() const override { return config_.num_envs; }
  int action_dim() const override { return 2; }
  int policy_obs_dim() const override { return 4; }
  int critic_obs_dim() const override { return 6; }
  double step_dt() const override { return config_.dt; }
  int max_episode_steps() const override { return config_.max_episode_steps; }

  void Reset() override;
  void Step(const Eigen::MatrixXf& actions) override;

  const Eigen::MatrixXf& policy_obs() const override { return policy_obs_; }
  const Eigen::MatrixXf& critic_obs() const override { return critic_obs_; }
  const Eigen::VectorXf& rewards() const override { return rewards_; }
  const Eigen::VectorXf& dones() const override { return dones_; }
  const Eigen::VectorXf& time_outs() const override { return time_outs_; }
  EpisodeStats& episode_stats() override { return stats_; }

  // Distance to the target per env, (num_envs).
  Eigen::VectorXd Distances() const;

 private:
  void ResetEnv(int i);
  void WriteObs(int i);

  PointMassConfig config_;
  std::vector<std::mt19937_64> rngs_;            // one per env
  Eigen::Matrix2Xd pos_, vel_, target_;          // (2 x num_envs)
  Eigen::VectorXi episode_step_;                 // (num_envs)
  Eigen::VectorXd episode_return_;               // (num_envs)
  Eigen::MatrixXf policy_obs_;                   // (4 x num_envs)
  Eigen::MatrixXf critic_obs_;                   // (6 x num_envs)
  Eigen::VectorXf rewards_, dones_, time_outs_;  // (num_envs)
  EpisodeStats stats_;
};

}  // namespace hmloco::rl::testing
