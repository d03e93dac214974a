// The data-parallel path without MPI: ranks are threads (thread_communicator.h). Oracles: the
// normalizer, advantage and gradient reductions equal the single-process quantities of the union
// of the ranks' data; 2 ranks x N envs train the same parameters as 1 process x 2N envs; a stop
// or a differing config on one rank is seen by all.
#include "rl/distributed.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <thread>

#include "rl/gae.h"
#include "rl/runner.h"
#include "rl/testing/point_mass_env.h"
#include "tests/thread_communicator.h"

namespace hmloco::rl {
namespace {

// Runs body(comm) on `ranks` threads, one communicator each.
void OnRanks(int ranks, const std::function<void(Communicator&)>& body) {
  testing::ThreadGroup group(ranks);
  std::vector<std::thread> threads;
  std::vector<std::string> errors(ranks);
  for (int r = 0; r < ranks; ++r) {
    threads.emplace_back([&, r] {
      testing::ThreadCommunicator comm(&group, r);
      try {
        body(comm);
      } catch (const std::exception& e) {
        errors[r] = e.what();
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (int r = 0; r < ranks; ++r) EXPECT_EQ(errors[r], "") << "rank " << r;
}

Eigen::MatrixXf RandomBatch(int rows, int cols, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(3.0f, 2.0f);
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

TEST(DistributedTest, ReducedMomentsEqualTheMomentsOfTheWholeBatch) {
  const Eigen::MatrixXf whole = RandomBatch(5, 30, 1);
  BatchMoments expected;
  ComputeMoments(whole, &expected);
  // Uneven shares (10 and 20 columns): the merge must weight by count.
  OnRanks(2, [&](Communicator& comm) {
    const int first = comm.rank() == 0 ? 0 : 10, count = comm.rank() == 0 ? 10 : 20;
    BatchMoments m;
    ComputeMoments(whole.middleCols(first, count), &m);
    ReduceMoments(comm, &m);
    EXPECT_DOUBLE_EQ(m.count, 30.0);
    for (int i = 0; i < 5; ++i) {
      EXPECT_NEAR(m.mean[i], expected.mean[i], 1e-12);
      EXPECT_NEAR(m.m2[i], expected.m2[i], 1e-9);
    }
  });
}

TEST(DistributedTest, NormalizersOfTheRanksMatchOneFedEveryColumn) {
  const Eigen::MatrixXf a = RandomBatch(4, 16, 2), b = RandomBatch(4, 16, 3);
  ObservationNormalizer single(4);
  single.Update(a);
  single.Update(b);
  OnRanks(2, [&](Communicator& comm) {
    ObservationNormalizer n(4);
    n.set_moments_reducer(MakeMomentsReducer(comm));
    const int half = comm.rank() * 8;
    n.Update(a.middleCols(half, 8));
    n.Update(b.middleCols(half, 8));
    EXPECT_DOUBLE_EQ(n.count(), single.count());
    EXPECT_LT((n.mean() - single.mean()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((n.var() - single.var()).cwiseAbs().maxCoeff(), 1e-12);
  });
}

TEST(DistributedTest, AdvantageMomentsAreTheJobs) {
  Eigen::MatrixXf whole = RandomBatch(1, 40, 4);
  Eigen::MatrixXf expected = whole;
  NormalizeAdvantages(&expected);
  OnRanks(2, [&](Communicator& comm) {
    Eigen::MatrixXf mine = whole.middleCols(comm.rank() * 20, 20);
    const MeanStd moments = ReduceMeanStd(comm, mine.data(), mine.size());
    NormalizeAdvantages(&mine, moments.mean, moments.std);
    EXPECT_LT((mine - expected.middleCols(comm.rank() * 20, 20)).cwiseAbs().maxCoeff(), 1e-6);
  });
}

TEST(DistributedTest, GradientsAreAveragedAndParametersBroadcast) {
  OnRanks(3, [&](Communicator& comm) {
    nn::Matrix w = nn::Matrix::Constant(2, 2, 0.0f), g = nn::Matrix::Constant(2, 2, 0.0f);
    nn::Matrix v = nn::Matrix::Constant(3, 1, 0.0f), h = nn::Matrix::Constant(3, 1, 0.0f);
    g.setConstant(static_cast<float>(comm.rank()));  // 0, 1, 2 -> mean 1
    h.setConstant(static_cast<float>(3 * comm.rank()));
    std::vector<float> scratch;
    AverageGradients(comm, {{"w", &w, &g}, {"v", &v, &h}}, &scratch);
    EXPECT_EQ(g, nn::Matrix::Constant(2, 2, 1.0f));
    EXPECT_EQ(h, nn::Matrix::Constant(3, 1, 3.0f));

    ActorCritic ac(3, 4, 2, ActorCriticConfig{{8}, {8}, "elu", 1.0, true, true, false},
                   /*seed=*/10 + comm.rank());
    ac.actor_normalizer()->Update(RandomBatch(3, 5, 20 + comm.rank()));
    BroadcastParameters(comm, &ac);
    ActorCritic root(3, 4, 2, ActorCriticConfig{{8}, {8}, "elu", 1.0, true, true, false}, 10);
    root.actor_normalizer()->Update(RandomBatch(3, 5, 20));
    EXPECT_EQ(ac.actor().Parameters()[0].value->eval(), root.actor().Parameters()[0].value->eval());
    EXPECT_EQ(ac.actor_normalizer()->mean(), root.actor_normalizer()->mean());
  });
}

struct RunSetup {
  testing::PointMassConfig env;
  ActorCriticConfig policy;
  PpoConfig ppo;
  RunSetup() {
    policy.actor_hidden_dims = {16};
    policy.critic_hidden_dims = {16};
    policy.actor_obs_normalization = policy.critic_obs_normalization = true;
    ppo.num_steps_per_env = 16;
    ppo.num_mini_batches = 1;  // one minibatch: the same samples on 1 or 2 ranks
    ppo.num_learning_epochs = 3;
    ppo.max_iterations = 4;
  }
};

std::vector<Eigen::MatrixXf> Parameters(OnPolicyRunner& runner) {
  std::vector<Eigen::MatrixXf> values;
  for (nn::Param& p : runner.actor_critic().Parameters()) values.push_back(*p.value);
  return values;
}

TEST(DistributedTest, TwoRanksOfNEnvsTrainLikeOneProcessOf2NEnvs) {
  RunSetup s;
  s.env.num_envs = 16;
  testing::PointMassEnv single_env(s.env);
  OnPolicyRunner single(&single_env, s.policy, s.ppo, /*seed=*/5);
  std::vector<IterationLog> single_logs;
  single.Learn([&](const IterationLog& log) {
    single_logs.push_back(log);
    return true;
  });
  const std::vector<Eigen::MatrixXf> expected = Parameters(single);

  OnRanks(2, [&](Communicator& comm) {
    testing::PointMassConfig mine = s.env;
    mine.num_envs = 8;
    mine.seed = s.env.seed + FirstEnvIndex(comm, mine.num_envs);  // env i draws seed + i
    testing::PointMassEnv env(mine);
    OnPolicyRunner runner(&env, s.policy, s.ppo, /*seed=*/5, &comm);
    std::vector<IterationLog> logs;
    runner.Learn([&](const IterationLog& log) {
      logs.push_back(log);
      return true;
    });
    const std::vector<Eigen::MatrixXf> got = Parameters(runner);
    ASSERT_EQ(got.size(), expected.size());
    // Float sums in another order (minibatch gather, gradient and loss reductions) differ by
    // ~1e-7 relative per step; 4 iterations x 3 epochs of Adam keep them far below 1e-4.
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_LT((got[i] - expected[i]).cwiseAbs().maxCoeff(), 1e-4) << "parameter " << i;
    }
    const auto& normalizer = *runner.actor_critic().actor_normalizer();
    const auto& expected_normalizer = *single.actor_critic().actor_normalizer();
    EXPECT_DOUBLE_EQ(normalizer.count(), expected_normalizer.count());
    EXPECT_LT((normalizer.mean() - expected_normalizer.mean()).cwiseAbs().maxCoeff(), 1e-5);
    ASSERT_EQ(logs.size(), single_logs.size());
    for (size_t k = 0; k < logs.size(); ++k) {
      EXPECT_EQ(logs[k].iteration_env_steps, single_logs[k].iteration_env_steps);
      EXPECT_EQ(logs[k].total_env_steps, single_logs[k].total_env_steps);
      EXPECT_EQ(logs[k].episodes, single_logs[k].episodes);
      EXPECT_NEAR(logs[k].mean_reward, single_logs[k].mean_reward, 1e-3);
      EXPECT_NEAR(logs[k].ppo.kl, single_logs[k].ppo.kl, 1e-5);
      EXPECT_NEAR(logs[k].ppo.value_loss, single_logs[k].ppo.value_loss, 1e-3);
      EXPECT_DOUBLE_EQ(logs[k].ppo.learning_rate, single_logs[k].ppo.learning_rate);
    }
  });
}

TEST(DistributedTest, AStopOnOneRankStopsEveryRankAfterTheSameIteration) {
  RunSetup s;
  s.env.num_envs = 4;
  s.ppo.max_iterations = 10;
  std::vector<int> done(2, -1);
  OnRanks(2, [&](Communicator& comm) {
    testing::PointMassEnv env(s.env);
    OnPolicyRunner runner(&env, s.policy, s.ppo, 1, &comm);
    runner.Learn([&](const IterationLog& log) { return !(comm.rank() == 1 && log.iteration == 2); });
    done[comm.rank()] = runner.iteration();
  });
  EXPECT_EQ(done[0], 2);
  EXPECT_EQ(done[1], 2);
}

TEST(DistributedTest, ADifferingConfigIsAnErrorOnEveryRankNamingTheRank) {
  std::vector<std::string> messages(3);
  testing::ThreadGroup group(3);
  std::vector<std::thread> threads;
  for (int r = 0; r < 3; ++r) {
    threads.emplace_back([&, r] {
      testing::ThreadCommunicator comm(&group, r);
      try {
        RequireSameOnEveryRank(comm, Fingerprint(r == 2 ? "env:\n  seed: 1" : "env: {}"),
                               "configuration");
      } catch (const std::runtime_error& e) {
        messages[r] = e.what();
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (const std::string& m : messages) {
    EXPECT_NE(m.find("rank 2's configuration differs from rank 0's"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace hmloco::rl
