// GAE against a hand-computed rollout with a time-out and a termination; the storage's flat
// layout, minibatch gather and shuffles.
#include "rl/gae.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "rl/rollout_storage.h"

namespace hmloco::rl {
namespace {

// 2 envs x 3 steps, gamma 0.9, lambda 0.8.
//   env 0: rewards 1, 2, 3; values 0.5, 1.0, 1.5; time-out at step 1; V(last) = 2.0.
//   env 1: rewards 0, -1, 1; values 0.2, 0.4, 0.6; termination at step 0; V(last) = 1.0.
// By hand (delta_t = r_t + gamma V_t to_t + (1 - d_t) gamma V_{t+1} - V_t,
//          A_t = delta_t + (1 - d_t) gamma lambda A_{t+1}):
//   env 0: t2: delta 3 + 1.8 - 1.5 = 3.3, A 3.3; t1 (time-out, bootstrapped with its own
//          value): delta 2 + 0.9 - 1.0 = 1.9, A 1.9; t0: delta 1 + 0.9 - 0.5 = 1.4,
//          A 1.4 + 0.72 * 1.9 = 2.768.
//   env 1: t2: delta 1 + 0.9 - 0.6 = 1.3, A 1.3; t1: delta -1 + 0.54 - 0.4 = -0.86,
//          A -0.86 + 0.72 * 1.3 = 0.076; t0 (termination): delta 0 - 0.2, A -0.2.
struct HandCase {
  Eigen::MatrixXf rewards{2, 3}, values{2, 3}, dones{2, 3}, time_outs{2, 3};
  Eigen::VectorXf last_values{2};
  Eigen::MatrixXf advantages{2, 3};
  HandCase() {
    rewards << 1, 2, 3, 0, -1, 1;
    values << 0.5, 1.0, 1.5, 0.2, 0.4, 0.6;
    dones << 0, 1, 0, 1, 0, 0;
    time_outs << 0, 1, 0, 0, 0, 0;
    last_values << 2.0, 1.0;
    advantages << 2.768, 1.9, 3.3, -0.2, 0.076, 1.3;
  }
};

TEST(GaeTest, HandComputedTimeOutAndTermination) {
  HandCase c;
  Eigen::MatrixXf advantages, returns;
  ComputeGae(c.rewards, c.values, c.dones, c.time_outs, c.last_values, 0.9f, 0.8f, &advantages,
             &returns);
  for (int e = 0; e < 2; ++e) {
    for (int t = 0; t < 3; ++t) {
      EXPECT_NEAR(advantages(e, t), c.advantages(e, t), 1e-5) << "env " << e << " step " << t;
      EXPECT_NEAR(returns(e, t), c.advantages(e, t) + c.values(e, t), 1e-5);
    }
  }
}

TEST(GaeTest, LambdaOneGammaOneIsTheMonteCarloReturn) {
  // Without episode ends, lambda = gamma = 1 gives the plain reward-to-go plus V(last).
  Eigen::MatrixXf rewards(1, 4), values(1, 4), zeros = Eigen::MatrixXf::Zero(1, 4);
  rewards << 1, 2, 3, 4;
  values << 0.3, -0.2, 0.7, 0.1;
  Eigen::VectorXf last(1);
  last << 5;
  Eigen::MatrixXf advantages, returns;
  ComputeGae(rewards, values, zeros, zeros, last, 1.0f, 1.0f, &advantages, &returns);
  EXPECT_NEAR(returns(0, 0), 15.0, 1e-5);
  EXPECT_NEAR(returns(0, 2), 12.0, 1e-5);
  EXPECT_NEAR(advantages(0, 1), 14.0 + 0.2, 1e-5);
}

TEST(GaeTest, NormalizeAdvantagesGivesZeroMeanUnitStd) {
  Eigen::MatrixXf a(2, 3);
  a << 1, 2, 3, 4, 5, 9;
  NormalizeAdvantages(&a);
  EXPECT_NEAR(a.mean(), 0.0, 1e-6);
  const double var = (a.array() - a.mean()).square().sum() / (a.size() - 1);  // Bessel
  EXPECT_NEAR(var, 1.0, 1e-5);
}

TEST(RolloutStorageTest, ReturnsMatchHandCaseAndFlatLayout) {
  HandCase c;
  RolloutStorage storage(/*num_envs=*/2, /*num_steps=*/3, /*actor_obs_dim=*/2,
                         /*critic_obs_dim=*/3, /*action_dim=*/1);
  for (int t = 0; t < 3; ++t) {
    Eigen::MatrixXf actor_obs(2, 2), critic_obs(3, 2), actions(1, 2), mean(1, 2), logp(1, 2),
        values(1, 2);
    for (int e = 0; e < 2; ++e) {
      actor_obs.col(e) << 10 * t + e, -(10 * t + e);
      critic_obs.col(e) << t, e, 7;
      actions(0, e) = 100 * t + e;
      mean(0, e) = 0.5f * (100 * t + e);
      logp(0, e) = -t - e;
      values(0, e) = c.values(e, t);
    }
    EXPECT_FALSE(storage.full());
    storage.RecordPolicyStep(actor_obs, critic_obs, actions, mean, logp, values);
    storage.RecordEnvStep(c.rewards.col(t), c.dones.col(t), c.time_outs.col(t));
  }
  EXPECT_TRUE(storage.full());
  storage.ComputeReturns(c.last_values.transpose(), 0.9f, 0.8f, /*normalize_advantages=*/false);
  EXPECT_TRUE(storage.advantages().isApprox(c.advantages, 1e-5f));

  // Sample t * num_envs + e is step t of env e in every buffer.
  const int indices[] = {5, 0, 3};  // (t2, e1), (t0, e0), (t1, e1)
  Minibatch mb;
  storage.Gather(indices, 3, &mb);
  ASSERT_EQ(mb.size(), 3);
  EXPECT_EQ(mb.actions(0, 0), 201);
  EXPECT_EQ(mb.actions(0, 1), 0);
  EXPECT_EQ(mb.actions(0, 2), 101);
  EXPECT_EQ(mb.actor_obs(1, 0), -21);
  EXPECT_EQ(mb.critic_obs(0, 2), 1);
  EXPECT_EQ(mb.critic_obs(1, 2), 1);
  EXPECT_FLOAT_EQ(mb.old_action_mean(0, 0), 100.5f);
  EXPECT_EQ(mb.old_log_prob(0, 0), -3);
  EXPECT_FLOAT_EQ(mb.old_values(0, 0), 0.6f);
  EXPECT_NEAR(mb.advantages(0, 0), 1.3, 1e-5);
  EXPECT_NEAR(mb.returns(0, 1), 2.768 + 0.5, 1e-5);
  EXPECT_NEAR(mb.advantages(0, 2), 0.076, 1e-5);

  storage.Clear();
  EXPECT_EQ(storage.step(), 0);
  EXPECT_THROW(storage.ComputeReturns(c.last_values.transpose(), 0.9f, 0.8f, false),
               std::logic_error);
}

TEST(RolloutStorageTest, RejectsWrongShapes) {
  RolloutStorage storage(2, 3, 2, 3, 1);
  Eigen::MatrixXf good2(2, 2), bad(3, 2), critic(3, 2), one(1, 2);
  EXPECT_THROW(storage.RecordPolicyStep(bad, critic, one, one, one, one), std::invalid_argument);
  EXPECT_THROW(storage.RecordPolicyStep(good2, critic, one, one, one, Eigen::MatrixXf(1, 3)),
               std::invalid_argument);
}

TEST(RolloutStorageTest, ShuffledIndicesArePermutationsFixedBySeed) {
  RolloutStorage storage(8, 5, 1, 1, 1);
  std::mt19937_64 rng_a(3), rng_b(3), rng_c(4);
  std::vector<int> a, b, c, a2;
  storage.ShuffledIndices(rng_a, &a);
  storage.ShuffledIndices(rng_b, &b);
  storage.ShuffledIndices(rng_c, &c);
  storage.ShuffledIndices(rng_a, &a2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a, a2);  // a new permutation per epoch
  std::vector<int> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> iota(40);
  std::iota(iota.begin(), iota.end(), 0);
  EXPECT_EQ(sorted, iota);
}

}  // namespace
}  // namespace hmloco::rl
