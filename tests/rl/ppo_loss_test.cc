// The PPO loss terms: the surrogate's clipping (which side passes a gradient), the clipped
// value loss, and finite-difference checks (double precision) of the gradients through the
// Gaussian log-prob and entropy w.r.t. the mean and log-std.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "policy/gaussian.h"
#include "rl/ppo_losses.h"

namespace hmloco::rl {
namespace {

using MatD = Mat<double>;

MatD Row(std::initializer_list<double> values) {
  MatD m(1, values.size());
  int i = 0;
  for (double v : values) m(0, i++) = v;
  return m;
}

TEST(ClippedSurrogateTest, GradientVanishesOnlyWhereTheClipIsActive) {
  const double eps = 0.2;
  // Samples: A > 0 with r = 1.5 (above the range), A > 0 with r = 0.5 (below), A < 0 with
  // r = 1.5, A < 0 with r = 0.5, A > 0 with r = 1.1 (inside).
  const MatD ratio = Row({1.5, 0.5, 1.5, 0.5, 1.1});
  const MatD adv = Row({2.0, 2.0, -3.0, -3.0, 1.0});
  const MatD old_log_prob = Row({-1.0, -2.0, -0.5, 0.3, -1.2});
  const MatD log_prob = old_log_prob.array() + ratio.array().log();
  MatD grad;
  const SurrogateStats s = ClippedSurrogate(log_prob, old_log_prob, adv, eps, &grad);
  const double n = 5;
  // A > 0, r > 1 + eps: the objective is capped at (1 + eps) A, no incentive to go further.
  EXPECT_EQ(grad(0, 0), 0.0);
  // A > 0, r < 1 - eps: the pessimistic (unclipped) term is active and pushes r up.
  EXPECT_NEAR(grad(0, 1), -2.0 * 0.5 / n, 1e-12);
  // A < 0, r > 1 + eps: unclipped term active, pushes r down.
  EXPECT_NEAR(grad(0, 2), 3.0 * 1.5 / n, 1e-12);
  // A < 0, r < 1 - eps: capped at (1 - eps) A.
  EXPECT_EQ(grad(0, 3), 0.0);
  // Inside the range: -A r / n.
  EXPECT_NEAR(grad(0, 4), -1.0 * 1.1 / n, 1e-12);
  const double expected_loss =
      (-(1.2 * 2.0) + -(0.5 * 2.0) + (1.5 * 3.0) + (0.8 * 3.0) + -(1.1 * 1.0)) / n;
  EXPECT_NEAR(s.loss, expected_loss, 1e-12);
  EXPECT_NEAR(s.clip_fraction, 4.0 / 5.0, 1e-12);
}

TEST(ValueLossTest, ClippedAndUnclippedValuesAndGradients) {
  const double clip = 0.2;
  const MatD old_values = Row({1.0, 1.0, 1.0});
  const MatD returns = Row({2.0, 2.0, 0.0});
  // v moves 0.5 towards the return (clipped term larger: gradient stops), 0.1 inside the range,
  // and 0.5 away from the return (unclipped term larger: gradient flows).
  const MatD values = Row({1.5, 1.1, 1.5});
  MatD grad;
  const double unclipped = ValueLoss(values, old_values, returns, clip, false, &grad);
  EXPECT_NEAR(unclipped, (0.25 + 0.81 + 2.25) / 3, 1e-12);
  EXPECT_NEAR(grad(0, 0), 2 * (1.5 - 2.0) / 3, 1e-12);
  const double clipped = ValueLoss(values, old_values, returns, clip, true, &grad);
  EXPECT_NEAR(clipped, (0.64 + 0.81 + 2.25) / 3, 1e-12);
  EXPECT_EQ(grad(0, 0), 0.0);
  EXPECT_NEAR(grad(0, 1), 2 * (1.1 - 2.0) / 3, 1e-12);
  EXPECT_NEAR(grad(0, 2), 2 * (1.5 - 0.0) / 3, 1e-12);
}

// Total PPO policy loss as a function of the distribution parameters:
// L = surrogate(log_prob(actions; mean, log_std)) - c_e * entropy(log_std).
struct PolicyLossCase {
  int action_dim = 3, batch = 16;
  double clip = 0.2, entropy_coef = 0.01;
  MatD actions, mean, log_std, old_log_prob, advantages;

  PolicyLossCase() {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> normal;
    actions.resize(action_dim, batch);
    mean.resize(action_dim, batch);
    log_std.resize(action_dim, 1);
    advantages.resize(1, batch);
    for (int i = 0; i < actions.size(); ++i) {
      mean.data()[i] = normal(rng);
      actions.data()[i] = mean.data()[i] + 0.8 * normal(rng);
    }
    log_std << -0.3, 0.1, 0.4;
    for (int b = 0; b < batch; ++b) advantages(0, b) = normal(rng);
    // Old log-probs spread around the current ones, so that ratios fall inside and outside
    // the clip range on both sides.
    MatD log_prob;
    GaussianLogProb(actions, mean, log_std, &log_prob);
    old_log_prob = log_prob;
    for (int b = 0; b < batch; ++b) old_log_prob(0, b) += 0.6 * std::sin(1.7 * b);
  }

  double Loss(const MatD& m, const MatD& ls) const {
    MatD log_prob, grad;
    GaussianLogProb(actions, m, ls, &log_prob);
    return ClippedSurrogate(log_prob, old_log_prob, advantages, clip, &grad).loss -
           entropy_coef * GaussianEntropy(ls);
  }

  void Gradients(MatD* grad_mean, MatD* grad_log_std) const {
    MatD log_prob, grad_log_prob;
    GaussianLogProb(actions, mean, log_std, &log_prob);
    ClippedSurrogate(log_prob, old_log_prob, advantages, clip, &grad_log_prob);
    grad_log_std->setZero(action_dim, 1);
    GaussianLogProbBackward(actions, mean, log_std, grad_log_prob, grad_mean, grad_log_std);
    grad_log_std->array() -= entropy_coef;  // d entropy / d log_std_i = 1
  }
};

TEST(PolicyLossGradientTest, FiniteDifferencesThroughLogProbAndEntropy) {
  PolicyLossCase c;
  {
    // Both clip branches are exercised.
    MatD log_prob, grad;
    GaussianLogProb(c.actions, c.mean, c.log_std, &log_prob);
    const SurrogateStats s =
        ClippedSurrogate(log_prob, c.old_log_prob, c.advantages, c.clip, &grad);
    ASSERT_GT(s.clip_fraction, 0.2);
    ASSERT_LT(s.clip_fraction, 0.8);
  }
  MatD grad_mean, grad_log_std;
  c.Gradients(&grad_mean, &grad_log_std);
  const double h = 1e-6;
  for (int i = 0; i < c.mean.size(); ++i) {
    MatD plus = c.mean, minus = c.mean;
    plus.data()[i] += h;
    minus.data()[i] -= h;
    const double fd = (c.Loss(plus, c.log_std) - c.Loss(minus, c.log_std)) / (2 * h);
    EXPECT_NEAR(grad_mean.data()[i], fd, 1e-7 + 1e-5 * std::abs(fd)) << "mean entry " << i;
  }
  for (int i = 0; i < c.action_dim; ++i) {
    MatD plus = c.log_std, minus = c.log_std;
    plus(i, 0) += h;
    minus(i, 0) -= h;
    const double fd = (c.Loss(c.mean, plus) - c.Loss(c.mean, minus)) / (2 * h);
    EXPECT_NEAR(grad_log_std(i, 0), fd, 1e-7 + 1e-5 * std::abs(fd)) << "log_std " << i;
  }
}

TEST(ValueLossGradientTest, FiniteDifferences) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  MatD values(1, 12), old_values(1, 12), returns(1, 12);
  for (int b = 0; b < 12; ++b) {
    old_values(0, b) = normal(rng);
    values(0, b) = old_values(0, b) + 0.4 * normal(rng);
    returns(0, b) = old_values(0, b) + normal(rng);
  }
  for (bool clipped : {false, true}) {
    MatD grad, unused;
    ValueLoss(values, old_values, returns, 0.2, clipped, &grad);
    for (int b = 0; b < 12; ++b) {
      MatD plus = values, minus = values;
      plus(0, b) += 1e-6;
      minus(0, b) -= 1e-6;
      const double fd = (ValueLoss(plus, old_values, returns, 0.2, clipped, &unused) -
                         ValueLoss(minus, old_values, returns, 0.2, clipped, &unused)) /
                        2e-6;
      EXPECT_NEAR(grad(0, b), fd, 1e-7 + 1e-5 * std::abs(fd)) << "sample " << b;
    }
  }
}

TEST(GaussianTest, LogProbEntropyAndKlClosedForms) {
  MatD a(1, 1), mu(1, 1), ls(1, 1), lp;
  a << 1.5;
  mu << 0.5;
  ls << std::log(2.0);
  GaussianLogProb(a, mu, ls, &lp);
  // N(0.5, 2^2) density at 1.5.
  EXPECT_NEAR(lp(0, 0), std::log(std::exp(-0.5 * 0.25) / (2.0 * std::sqrt(2 * M_PI))), 1e-12);
  EXPECT_NEAR(GaussianEntropy(ls), 0.5 * std::log(2 * M_PI * M_E * 4.0), 1e-12);
  // KL(N(0, 1) || N(1, 2^2)) = log 2 + (1 + 1) / 8 - 1/2.
  MatD old_mu(1, 1), old_ls(1, 1);
  old_mu << 0.0;
  old_ls << 0.0;
  mu << 1.0;
  EXPECT_NEAR(GaussianKlMean(old_mu, old_ls, mu, ls), std::log(2.0) + 0.25 - 0.5, 1e-12);
  EXPECT_NEAR(GaussianKlMean(mu, ls, mu, ls), 0.0, 1e-12);
}

TEST(GaussianTest, FloatAndDoubleAgree) {
  PolicyLossCase c;
  MatD lp_d;
  GaussianLogProb(c.actions, c.mean, c.log_std, &lp_d);
  Mat<float> lp_f;
  GaussianLogProb<float>(c.actions.cast<float>(), c.mean.cast<float>(), c.log_std.cast<float>(),
                         &lp_f);
  EXPECT_TRUE(lp_f.cast<double>().isApprox(lp_d, 1e-5));
}

}  // namespace
}  // namespace hmloco::rl
