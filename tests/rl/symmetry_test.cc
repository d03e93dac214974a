// Symmetry augmentation: the extended minibatch holds the original samples then their mirrors
// (scalars repeated), the mirror loss and its gradient through the actor match finite
// differences, PPO measures its KL on the collected samples only, and bad maps are refused.
#include "rl/symmetry.h"

#include <gtest/gtest.h>

#include "envs/env_config.h"
#include "rl/ppo.h"

namespace hmloco::rl {
namespace {

// A 4-entry mirror: swap 0 <-> 1, flip the sign of 2, keep 3.
SignedPermutation Mirror4() { return {{1, 0, 2, 3}, {1, 1, -1, 1}}; }
// Actions: swap 0 <-> 1 with a sign flip on both.
SignedPermutation MirrorActions() { return {{1, 0}, {-1, -1}}; }

ActorCriticConfig SmallConfig() {
  ActorCriticConfig c;
  c.actor_hidden_dims = {8, 6};
  c.critic_hidden_dims = {5};
  return c;
}

Minibatch RandomBatch(int n) {
  Minibatch b;
  b.actor_obs = Eigen::MatrixXf::Random(4, n);
  b.critic_obs = Eigen::MatrixXf::Random(4, n);
  b.actions = Eigen::MatrixXf::Random(2, n);
  b.old_action_mean = Eigen::MatrixXf::Random(2, n);
  b.old_log_prob = Eigen::MatrixXf::Random(1, n);
  b.old_values = Eigen::MatrixXf::Random(1, n);
  b.returns = Eigen::MatrixXf::Random(1, n);
  b.advantages = Eigen::MatrixXf::Random(1, n);
  return b;
}

TEST(Symmetry, AugmentedBatchHoldsOriginalsThenMirrors) {
  ActorCritic ac(4, 4, 2, SmallConfig(), 1);
  SymmetryExtension ext({true, 0.0}, Mirror4(), Mirror4(), MirrorActions(), ac);
  const Minibatch b = RandomBatch(5);
  const Minibatch& out = ext.Extend(b);
  ASSERT_EQ(out.size(), 10);
  EXPECT_EQ(out.actor_obs.leftCols(5), b.actor_obs);
  EXPECT_EQ(out.actor_obs(0, 7), b.actor_obs(1, 2));
  EXPECT_EQ(out.actor_obs(1, 7), b.actor_obs(0, 2));
  EXPECT_EQ(out.actor_obs(2, 7), -b.actor_obs(2, 2));
  EXPECT_EQ(out.critic_obs(3, 9), b.critic_obs(3, 4));
  EXPECT_EQ(out.actions(0, 5), -b.actions(1, 0));
  EXPECT_EQ(out.old_action_mean(1, 6), -b.old_action_mean(0, 1));
  for (const auto& [extended, original] :
       {std::pair{&out.old_log_prob, &b.old_log_prob}, std::pair{&out.old_values, &b.old_values},
        std::pair{&out.returns, &b.returns}, std::pair{&out.advantages, &b.advantages}}) {
    EXPECT_EQ(extended->leftCols(5), *original);
    EXPECT_EQ(extended->rightCols(5), *original);
  }
  // Without augmentation the batch passes through.
  SymmetryExtension loss_only({false, 1.0}, Mirror4(), Mirror4(), MirrorActions(), ac);
  EXPECT_EQ(&loss_only.Extend(b), &b);
}

TEST(Symmetry, MirrorLossGradientMatchesFiniteDifferences) {
  ActorCritic ac(4, 4, 2, SmallConfig(), 2);
  const double coef = 0.7;
  SymmetryExtension ext({false, coef}, Mirror4(), Mirror4(), MirrorActions(), ac);
  const Minibatch b = RandomBatch(6);
  // The targets are M_a mu(x) from the PPO forward; hold them fixed for the differences.
  ac.Evaluate(b.actor_obs, b.critic_obs, b.actions);
  Eigen::MatrixXf targets(2, 6);
  MirrorActions().Apply(ac.eval_action_mean(), targets);
  Eigen::MatrixXf mirrored(4, 6);
  Mirror4().Apply(b.actor_obs, mirrored);
  auto loss_at = [&]() {
    Eigen::MatrixXf grad;
    const Eigen::MatrixXf means = ac.actor().Forward(mirrored);
    return SymmetryExtension::MirrorLoss(means, targets, coef, &grad);
  };

  ac.ZeroGrad();
  ac.Evaluate(b.actor_obs, b.critic_obs, b.actions);
  const double loss = ext.AccumulateGradients(ac, b);
  EXPECT_NEAR(loss, loss_at(), 1e-6);
  EXPECT_GT(loss, 0.0);
  int checked = 0;
  for (const nn::Param& p : ac.actor().Parameters()) {
    for (Eigen::Index k = 0; k < p.value->size(); k += 3) {
      const float saved = p.value->data()[k];
      const float eps = 1e-2f;
      p.value->data()[k] = saved + eps;
      const double up = loss_at();
      p.value->data()[k] = saved - eps;
      const double down = loss_at();
      p.value->data()[k] = saved;
      const double numeric = (up - down) / (2.0 * eps);
      EXPECT_NEAR(p.grad->data()[k], numeric, 2e-3 + 2e-2 * std::abs(numeric)) << p.name << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
  // The critic and the log-std get nothing from the mirror loss.
  for (const nn::Param& p : ac.critic().Parameters()) EXPECT_TRUE(p.grad->isZero()) << p.name;
}

TEST(Symmetry, PpoMeasuresTheKlOnTheCollectedSamples) {
  // A policy trained a few steps (so mu(M x) != M mu(x)) and its stats with and without
  // augmentation, from the same weights: the KL of the first step is 0 in both (old == new on
  // the collected samples), though the mirrored samples' means differ from their "old" ones.
  ActorCritic ac(4, 4, 2, SmallConfig(), 3);
  for (const nn::Param& p : ac.Parameters()) *p.value += Eigen::MatrixXf::Random(p.value->rows(), p.value->cols()) * 0.3f;
  PpoConfig config;
  config.schedule = "fixed";
  Minibatch b = RandomBatch(8);
  ac.Evaluate(b.actor_obs, b.critic_obs, b.actions);
  b.old_action_mean = ac.eval_action_mean();
  SymmetryExtension ext({true, 0.0}, Mirror4(), Mirror4(), MirrorActions(), ac);
  Ppo ppo(&ac, config);
  ppo.set_extension(&ext);
  const MinibatchStats stats = ppo.UpdateMinibatch(b, ac.log_std());
  EXPECT_NEAR(stats.kl, 0.0, 1e-9);
}

TEST(Symmetry, RefusesMapsThatDoNotFitAndNormalizedInputs) {
  ActorCritic ac(4, 4, 2, SmallConfig(), 1);
  EXPECT_THROW(SymmetryExtension({true, 0.0}, SignedPermutation::Identity(3), Mirror4(),
                                 MirrorActions(), ac),
               std::invalid_argument);
  const SignedPermutation not_involution{{1, 2, 0, 3}, {1, 1, 1, 1}};
  EXPECT_THROW(SymmetryExtension({true, 0.0}, not_involution, Mirror4(), MirrorActions(), ac),
               std::invalid_argument);
  ActorCriticConfig normalized = SmallConfig();
  normalized.actor_obs_normalization = true;
  ActorCritic with_normalizer(4, 4, 2, normalized, 1);
  EXPECT_THROW(SymmetryExtension({true, 0.0}, Mirror4(), Mirror4(), MirrorActions(),
                                 with_normalizer),
               ConfigError);
  EXPECT_THROW((SymmetryConfig{false, -1.0}.Validate()), ConfigError);
}

}  // namespace
}  // namespace hmloco::rl
