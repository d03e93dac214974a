// The PPO benchmark's FLOP count against the hand count of the layer shapes, and a complete
// result on the point-mass env.
#include "rl/ppo_benchmark.h"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "rl/testing/point_mass_env.h"

namespace hmloco::rl {
namespace {

TEST(PpoBenchmarkTest, CountsTheGemmFlopsAndFillsEveryFigure) {
  Eigen::setNbThreads(1);
  testing::PointMassConfig env_config;
  env_config.num_envs = 32;
  testing::PointMassEnv env(env_config);
  PpoBenchmarkConfig config;
  config.policy.actor_hidden_dims = {16, 8};
  config.policy.critic_hidden_dims = {8};
  config.ppo.num_steps_per_env = 8;
  config.ppo.num_mini_batches = 4;
  config.minibatch_repeats = 3;
  const PpoBenchmarkResult r = RunPpoBenchmark(env, config);
  // Actor 4 -> 16 -> 8 -> 2, critic 6 -> 8 -> 1. Per layer 2 in out forward, 2 in out for the
  // weight gradient, 2 in out for the input gradient except in the first layers.
  const double actor = 4.0 * 4 * 16 + 6.0 * 16 * 8 + 6.0 * 8 * 2;
  const double critic = 4.0 * 6 * 8 + 6.0 * 8 * 1;
  EXPECT_DOUBLE_EQ(r.flops_per_sample, actor + critic);
  EXPECT_EQ(r.minibatch_size, 32 * 8 / 4);
  EXPECT_EQ(r.iteration_env_steps, 32 * 8);
  EXPECT_EQ(r.threads, 1);
  for (double v : {r.update_samples_per_s, r.gflops, r.gemm_peak_gflops, r.collect_s, r.update_s,
                   r.forward_s, r.backward_s, r.forward_backward_gflops}) {
    EXPECT_GT(v, 0.0);
  }
  EXPECT_NEAR(r.gflops, r.flops_per_sample * r.update_samples_per_s * 1e-9, 1e-9 * r.gflops);
}

}  // namespace
}  // namespace hmloco::rl
