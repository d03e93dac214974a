#include "rl/testing/point_mass_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hmloco::rl::testing {
namespace {

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

}  // namespace

PointMassEnv::PointMassEnv(const PointMassConfig& config) : config_(config) {
  if (config.num_envs <= 0 || config.max_episode_steps <= 0 || !(config.dt > 0.0)) {
    throw std::invalid_argument("PointMassEnv: num_envs, max_episode_steps and dt must be > 0");
  }
  const int n = config.num_envs;
  for (int i = 0; i < n; ++i) rngs_.emplace_back(config.seed + static_cast<uint64_t>(i));
  pos_.setZero(2, n);
  vel_.setZero(2, n);
  target_.setZero(2, n);
  episode_step_.setZero(n);
  episode_return_.setZero(n);
  policy_obs_.setZero(4, n);
  critic_obs_.setZero(6, n);
  rewards_.setZero(n);
  dones_.setZero(n);
  time_outs_.setZero(n);
  stats_.names = {"final_distance"};
  stats_.sums = {0.0};
}

void PointMassEnv::ResetEnv(int i) {
  std::mt19937_64& rng = rngs_[i];
  const double s = config_.spawn;
  for (int k = 0; k < 2; ++k) {
    pos_(k, i) = Uniform(rng, -s, s);
    target_(k, i) = Uniform(rng, -s, s);
  }
  vel_.col(i).setZero();
  episode_step_[i] = 0;
  episode_return_[i] = 0.0;
}

void PointMassEnv::WriteObs(int i) {
  const Eigen::Vector2d err = target_.col(i) - pos_.col(i);
  policy_obs_.col(i) << static_cast<float>(err.x()), static_cast<float>(err.y()),
      static_cast<float>(vel_(0, i)), static_cast<float>(vel_(1, i));
  critic_obs_.col(i).head<4>() = policy_obs_.col(i);
  critic_obs_(4, i) = static_cast<float>(pos_(0, i));
  critic_obs_(5, i) = static_cast<float>(pos_(1, i));
}

void PointMassEnv::Reset() {
  for (int i = 0; i < config_.num_envs; ++i) {
    ResetEnv(i);
    if (config_.random_initial_episode_length) {
      episode_step_[i] = static_cast<int>(rngs_[i]() % config_.max_episode_steps);
    }
    WriteObs(i);
  }
  rewards_.setZero();
  dones_.setZero();
  time_outs_.setZero();
}

void PointMassEnv::Step(const Eigen::MatrixXf& actions) {
  if (actions.rows() != 2 || actions.cols() != config_.num_envs) {
    throw std::invalid_argument("PointMassEnv::Step: actions must be (2 x num_envs)");
  }
  const double dt = config_.dt;
  for (int i = 0; i < config_.num_envs; ++i) {
    for (int k = 0; k < 2; ++k) {
      const double a = std::clamp(static_cast<double>(actions(k, i)), -1.0, 1.0);
      vel_(k, i) += dt * (config_.gain * a - config_.damping * vel_(k, i));
      pos_(k, i) += dt * vel_(k, i);
      if (std::abs(pos_(k, i)) > config_.arena) {
        pos_(k, i) = std::clamp(pos_(k, i), -config_.arena, config_.arena);
        vel_(k, i) = 0.0;
      }
    }
    const double distance = (target_.col(i) - pos_.col(i)).norm();
    rewards_[i] = static_cast<float>(-distance);
    episode_return_[i] += -distance;
    ++episode_step_[i];
    const bool time_out = episode_step_[i] >= config_.max_episode_steps;
    dones_[i] = time_out ? 1.0f : 0.0f;
    time_outs_[i] = dones_[i];
    if (time_out) {
      ++stats_.episodes;
      stats_.return_sum += episode_return_[i];
      stats_.length_s_sum += episode_step_[i] * dt;
      stats_.sums[0] += distance;
      ResetEnv(i);
    }
    WriteObs(i);
  }
}

Eigen::VectorXd PointMassEnv::Distances() const {
  return (target_ - pos_).colwise().norm().transpose();
}

}  // namespace hmloco::rl::testing
