// PPO (the real runner and update) learns the point-mass reaching task to a fixed threshold.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "rl/runner.h"
#include "rl/testing/point_mass_env.h"

namespace hmloco::rl {
namespace {

// Mean episode return of the deterministic policy over full episodes of fresh envs.
double EvaluateReturn(ActorCritic& policy, uint64_t seed, double* final_distance) {
  testing::PointMassConfig config;
  config.num_envs = 256;
  config.random_initial_episode_length = false;
  config.seed = seed;
  testing::PointMassEnv env(config);
  env.Reset();
  for (int t = 0; t < config.max_episode_steps; ++t)
    env.Step(policy.ActInference(env.policy_obs()));
  const EpisodeStats& stats = env.episode_stats();
  EXPECT_EQ(stats.episodes, config.num_envs);
  *final_distance = stats.sums[0] / stats.episodes;
  return stats.return_sum / stats.episodes;
}

// A hand-tuned PD controller on the same env: the analytic reference for a good policy.
double PdReturn(uint64_t seed) {
  testing::PointMassConfig config;
  config.num_envs = 256;
  config.random_initial_episode_length = false;
  config.seed = seed;
  testing::PointMassEnv env(config);
  env.Reset();
  Eigen::MatrixXf actions(2, config.num_envs);
  for (int t = 0; t < config.max_episode_steps; ++t) {
    const Eigen::MatrixXf& obs = env.policy_obs();
    actions = (3.0f * obs.topRows(2) - 1.2f * obs.bottomRows(2)).cwiseMax(-1.0f).cwiseMin(1.0f);
    env.Step(actions);
  }
  return env.episode_stats().return_sum / env.episode_stats().episodes;
}

TEST(PpoLearningTest, PointMassReachesTarget) {
  // These 64-unit networks gain nothing from threads, and on a loaded host every parallel GEMM
  // waits for a descheduled worker: run Eigen single-threaded (the result does not depend on it).
  Eigen::setNbThreads(1);
  testing::PointMassConfig env_config;
  env_config.num_envs = 64;
  env_config.seed = 1;
  testing::PointMassEnv env(env_config);

  ActorCriticConfig policy;
  policy.actor_hidden_dims = {64, 64};
  policy.critic_hidden_dims = {64, 64};
  policy.activation = "elu";
  PpoConfig ppo;
  ppo.max_iterations = 60;
  ppo.num_steps_per_env = 24;
  ppo.gamma = 0.97;

  OnPolicyRunner runner(&env, policy, ppo, /*seed=*/7);
  double before_distance = 0.0;
  const double before = EvaluateReturn(runner.actor_critic(), 1000, &before_distance);
  double first_train_return = NAN, last_train_return = NAN;
  runner.Learn([&](const IterationLog& log) {
    if (std::isnan(first_train_return) && log.episodes > 0) first_train_return = log.mean_reward;
    last_train_return = log.mean_reward;
    EXPECT_TRUE(std::isfinite(log.ppo.value_loss));
    EXPECT_TRUE(std::isfinite(log.ppo.surrogate_loss));
    return true;
  });
  EXPECT_EQ(runner.iteration(), ppo.max_iterations);
  EXPECT_EQ(runner.total_env_steps(),
            int64_t{ppo.max_iterations} * ppo.num_steps_per_env * env_config.num_envs);

  double after_distance = 0.0;
  const double after = EvaluateReturn(runner.actor_critic(), 1000, &after_distance);
  const double pd = PdReturn(1000);
  std::printf(
      "return: untrained %.2f, trained %.2f, PD reference %.2f; final distance %.3f -> "
      "%.3f; training return %.2f -> %.2f\n",
      before, after, pd, before_distance, after_distance, first_train_return, last_train_return);
  // Untrained about -50; the PD reference about -5.4; seeds 1..7 reach -4.6..-4.9.
  EXPECT_GT(after, -6.5);
  EXPECT_LT(after_distance, 0.05);
  EXPECT_GT(last_train_return, first_train_return);
}

}  // namespace
}  // namespace hmloco::rl
