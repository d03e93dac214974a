// The actor-critic: sampling statistics, log-probs consistent between Act and Evaluate,
// Backward against finite differences of the whole network (float, loose tolerance), inference
// with a frozen normalizer.
#include "policy/actor_critic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "policy/gaussian.h"

namespace hmloco {
namespace {

ActorCriticConfig SmallConfig() {
  ActorCriticConfig c;
  c.actor_hidden_dims = {16, 8};
  c.critic_hidden_dims = {12};
  c.activation = "tanh";
  c.init_noise_std = 0.5;
  c.orthogonal_init = false;  // larger output weights than the 0.01 gain: the mean matters
  return c;
}

Eigen::MatrixXf Random(int rows, int cols, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal;
  Eigen::MatrixXf m(rows, cols);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

TEST(ActorCriticTest, ActSamplesAroundTheMeanWithTheConfiguredStd) {
  ActorCritic ac(5, 7, 3, SmallConfig(), 1);
  const int n = 20000;
  Eigen::MatrixXf obs = Random(5, 1, 2).replicate(1, n);
  Eigen::MatrixXf critic_obs = Random(7, 1, 3).replicate(1, n);
  std::mt19937_64 rng(4);
  ac.Act(obs, critic_obs, rng);
  ASSERT_EQ(ac.actions().rows(), 3);
  ASSERT_EQ(ac.actions().cols(), n);
  const Eigen::VectorXf mean = ac.action_mean().col(0);
  const Eigen::MatrixXf z = (ac.actions().colwise() - mean) / 0.5f;
  EXPECT_NEAR(z.mean(), 0.0, 0.02);
  EXPECT_NEAR(z.array().square().mean(), 1.0, 0.03);
  EXPECT_NEAR(ac.MeanActionStd(), 0.5, 1e-6);
  EXPECT_EQ(ac.values().cols(), n);

  // Evaluate of the sampled actions gives the log-probs Act returned.
  const Eigen::MatrixXf actions = ac.actions();
  const Eigen::MatrixXf log_prob = ac.actions_log_prob();
  ac.Evaluate(obs, critic_obs, actions);
  EXPECT_TRUE(ac.eval_log_prob().isApprox(log_prob, 1e-5f));
  // Same seed, same samples.
  ActorCritic ac2(5, 7, 3, SmallConfig(), 1);
  std::mt19937_64 rng2(4);
  ac2.Act(obs, critic_obs, rng2);
  EXPECT_EQ(ac2.actions(), actions);
}

// L = sum_b w_b log_prob_b + sum_b u_b value_b + k entropy, in float; gradients from Backward
// against central differences.
TEST(ActorCriticTest, BackwardMatchesFiniteDifferences) {
  ActorCritic ac(4, 6, 2, SmallConfig(), 3);
  const int batch = 8;
  const Eigen::MatrixXf obs = Random(4, batch, 5), critic_obs = Random(6, batch, 6);
  const Eigen::MatrixXf actions = Random(2, batch, 7);
  const Eigen::MatrixXf w = Random(1, batch, 8), u = Random(1, batch, 9);
  const double k = 0.3;
  auto loss = [&]() {
    ac.Evaluate(obs, critic_obs, actions);
    return (w.cast<double>().array() * ac.eval_log_prob().cast<double>().array()).sum() +
           (u.cast<double>().array() * ac.eval_values().cast<double>().array()).sum() +
           k * ac.Entropy();
  };
  loss();
  ac.ZeroGrad();
  ac.Backward(w, u, k);
  int checked = 0;
  for (nn::Param& p : ac.Parameters()) {
    // A few entries of every parameter tensor.
    for (Eigen::Index i = 0; i < p.value->size();
         i += std::max<Eigen::Index>(1, p.value->size() / 4)) {
      const float saved = p.value->data()[i];
      const float h = 1e-2f;
      p.value->data()[i] = saved + h;
      const double plus = loss();
      p.value->data()[i] = saved - h;
      const double minus = loss();
      p.value->data()[i] = saved;
      const double fd = (plus - minus) / (2.0 * h);
      const double analytic = p.grad->data()[i];
      EXPECT_NEAR(analytic, fd, 2e-2 * (1.0 + std::abs(fd))) << p.name << " entry " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(ActorCriticTest, NormalizersUpdateInActAndFreezeInInference) {
  ActorCriticConfig c = SmallConfig();
  c.actor_obs_normalization = true;
  c.critic_obs_normalization = true;
  ActorCritic ac(3, 4, 2, c, 1);
  const Eigen::MatrixXf obs = Random(3, 50, 1).array() * 10.0f + 5.0f;
  const Eigen::MatrixXf critic_obs = Random(4, 50, 2);
  std::mt19937_64 rng(1);
  ac.Act(obs, critic_obs, rng);
  EXPECT_DOUBLE_EQ(ac.actor_normalizer()->count(), 50.0);
  EXPECT_DOUBLE_EQ(ac.critic_normalizer()->count(), 50.0);
  // The recorded network input is the normalized observation.
  Eigen::MatrixXf expected;
  ac.actor_normalizer()->Normalize(obs, &expected);
  EXPECT_EQ(ac.actor_input(), expected);
  // Inference: the mean of the normalized input, statistics unchanged.
  const Eigen::MatrixXf mean = ac.action_mean();
  EXPECT_TRUE(ac.ActInference(obs).isApprox(mean));
  ac.Value(critic_obs);
  EXPECT_DOUBLE_EQ(ac.actor_normalizer()->count(), 50.0);
  EXPECT_DOUBLE_EQ(ac.critic_normalizer()->count(), 50.0);
}

TEST(ActorCriticTest, ConfigErrorsNameTheField) {
  ActorCriticConfig c = SmallConfig();
  c.activation = "swish";
  try {
    ActorCritic ac(3, 3, 1, c, 0);
    FAIL() << "expected a ConfigError";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("policy.activation"), std::string::npos) << e.what();
  }
  c = SmallConfig();
  c.init_noise_std = 0.0;
  EXPECT_THROW(ActorCritic(3, 3, 1, c, 0), std::exception);
}

}  // namespace
}  // namespace hmloco
