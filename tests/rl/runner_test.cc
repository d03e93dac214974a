// The runner: same seed -> identical training, another seed differs; the iteration log's
// counters and episode statistics; the iteration budget and the stop request.
#include "rl/runner.h"

#include <gtest/gtest.h>

#include "envs/env_config.h"
#include "rl/testing/point_mass_env.h"

namespace hmloco::rl {
namespace {

struct RunnerSetup {
  testing::PointMassConfig env_config;
  ActorCriticConfig policy;
  PpoConfig ppo;
  RunnerSetup() {
    env_config.num_envs = 16;
    policy.actor_hidden_dims = {16};
    policy.critic_hidden_dims = {16};
    ppo.num_steps_per_env = 24;
    ppo.max_iterations = 3;
  }
};

std::vector<Eigen::MatrixXf> TrainedParameters(const RunnerSetup& s, uint64_t seed) {
  testing::PointMassEnv env(s.env_config);
  OnPolicyRunner runner(&env, s.policy, s.ppo, seed);
  runner.Learn();
  std::vector<Eigen::MatrixXf> values;
  for (nn::Param& p : runner.actor_critic().Parameters()) values.push_back(*p.value);
  return values;
}

TEST(RunnerTest, SameSeedSameTrainingOtherSeedDiffers) {
  RunnerSetup s;
  const auto a = TrainedParameters(s, 5), b = TrainedParameters(s, 5), c = TrainedParameters(s, 6);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "parameter " << i;
  EXPECT_NE(a[0], c[0]);
}

TEST(RunnerTest, IterationLogCountsAndEpisodeStatistics) {
  RunnerSetup s;
  testing::PointMassEnv env(s.env_config);
  OnPolicyRunner runner(&env, s.policy, s.ppo, 1);
  std::vector<IterationLog> logs;
  runner.Learn([&](const IterationLog& log) {
    logs.push_back(log);
    return true;
  });
  ASSERT_EQ(logs.size(), 3u);
  int episodes = 0;
  for (size_t i = 0; i < logs.size(); ++i) {
    const IterationLog& log = logs[i];
    EXPECT_EQ(log.iteration, static_cast<int>(i) + 1);
    EXPECT_EQ(log.max_iterations, 3);
    EXPECT_EQ(log.iteration_env_steps, 16 * 24);
    EXPECT_EQ(log.total_env_steps, static_cast<int64_t>(i + 1) * 16 * 24);
    EXPECT_GT(log.collection_s, 0.0);
    EXPECT_GT(log.update_s, 0.0);
    EXPECT_EQ(log.ppo.num_minibatch_updates, 5 * 4);
    EXPECT_GT(log.ppo.learning_rate, 0.0);
    ASSERT_EQ(log.episode_names, std::vector<std::string>{"final_distance"});
    ASSERT_EQ(log.episode_means.size(), 1u);
    episodes += log.episodes;
    if (log.episodes > 0) {
      // Rewards are -distance per step: the mean return is negative and at most one episode
      // long; episodes end only by time-out.
      EXPECT_LT(log.mean_reward, 0.0);
      EXPECT_LE(log.mean_episode_length, 50.0 + 1e-9);
      EXPECT_NEAR(log.mean_episode_length_s, log.mean_episode_length * 0.1, 1e-9);
      EXPECT_EQ(log.termination_rate, 0.0);
    }
  }
  // Every env times out within its first 50 steps, and 72 steps were run.
  EXPECT_GE(episodes, 16);
  EXPECT_EQ(runner.iteration(), 3);
}

TEST(RunnerTest, CallbackAndStopRequestEndTheLoop) {
  RunnerSetup s;
  s.ppo.max_iterations = 10;
  testing::PointMassEnv env(s.env_config);
  OnPolicyRunner runner(&env, s.policy, s.ppo, 1);
  runner.Learn([](const IterationLog& log) { return log.iteration < 2; });
  EXPECT_EQ(runner.iteration(), 2);
  runner.Learn([&](const IterationLog&) {
    runner.RequestStop();
    return true;
  });
  EXPECT_EQ(runner.iteration(), 3);
}

TEST(RunnerTest, TooManyMinibatchesIsAConfigError) {
  RunnerSetup s;
  s.env_config.num_envs = 2;
  s.ppo.num_steps_per_env = 2;
  s.ppo.num_mini_batches = 5;
  testing::PointMassEnv env(s.env_config);
  try {
    OnPolicyRunner runner(&env, s.policy, s.ppo, 1);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "ppo.num_mini_batches");
  }
  s.ppo.num_mini_batches = 4;
  s.ppo.schedule = "cosine";
  try {
    OnPolicyRunner runner(&env, s.policy, s.ppo, 1);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "ppo.schedule");
  }
}

}  // namespace
}  // namespace hmloco::rl
