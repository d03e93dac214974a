// `mpirun -np 2 hmloco train` on the real binary (skipped in a build without MPI): two ranks of
// N envs train the same parameters as one process of 2N envs; a job resumes on another number
// of ranks; ranks with different configs, an env count that does not split over the ranks and a
// killed rank each end the job non-zero within seconds, naming the reason. `train-eds` runs as
// 2 ranks too, its batch split over them.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "app/child_process.h"
#include "rl/checkpoint.h"
#include "perception/eds/eds_model.h"
#include "tests/app/read_file.h"
#include "tests/app/tiny_dataset.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

#ifdef HMLOCO_WITH_MPI

// Root in containers, 2 cores shared with other tests: the flags of docs/distributed.md.
std::vector<std::string> Mpirun(int ranks) {
  return {"--allow-run-as-root", "--oversubscribe", "--bind-to", "none",
          "--mca", "btl_vader_single_copy_mechanism", "none", "-np", std::to_string(ranks)};
}

// A tiny flat run: 8 envs (4 per rank on 2), one minibatch, so that 1 and 2 ranks update on the
// same samples.
std::vector<std::string> TinyTrain(const fs::path& run_dir, int iterations) {
  return {HMLOCO_BINARY, "train", "--config", HMLOCO_SOURCE_DIR "/configs/train/flat.yaml",
          "--run-dir", run_dir.string(),
          "--set", "env.num_envs=8", "--set", "env.threads=1",
          "--set", "ppo.num_steps_per_env=8", "--set", "ppo.num_mini_batches=1",
          "--set", "ppo.num_learning_epochs=2",
          "--set", "ppo.max_iterations=" + std::to_string(iterations),
          "--set", "policy.actor_hidden_dims=[32,32]", "--set", "policy.critic_hidden_dims=[32,32]"};
}

struct Outcome {
  int status = -1;
  double seconds = 0.0;
  std::string log;
};

Outcome RunJob(const std::vector<std::string>& args, const fs::path& log) {
  setenv("OMP_WAIT_POLICY", "passive", 0);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = StartProcess(args[0], {args.begin() + 1, args.end()}, log);
  Outcome out;
  out.status = WaitProcess(pid);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.log = ReadAll(log.string());
  return out;
}

std::vector<std::string> Join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<Eigen::MatrixXf> Weights(const fs::path& checkpoint) {
  auto ac = rl::LoadPolicy(checkpoint.string());
  std::vector<Eigen::MatrixXf> values;
  for (nn::Param& p : ac->Parameters()) values.push_back(*p.value);
  return values;
}

class MpiTrainTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hmloco_mpi_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A machine where the launcher itself cannot start two processes (no shared memory, a
    // sandbox without process spawning) says so and skips, rather than failing hmloco's tests.
    const Outcome probe = RunJob(Join(Join({HMLOCO_MPIEXEC}, Mpirun(2)), {"/bin/true"}),
                                 dir_ / "probe.log");
    if (probe.status != 0) {
      GTEST_SKIP() << HMLOCO_MPIEXEC << " cannot start 2 processes here (status " << probe.status
                   << "):\n" << probe.log;
    }
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> MpiTrain(int ranks, const fs::path& run_dir, int iterations) {
    return Join(Join({HMLOCO_MPIEXEC}, Mpirun(ranks)), TinyTrain(run_dir, iterations));
  }
  fs::path dir_;
};

TEST_F(MpiTrainTest, TwoRanksTrainLikeOneProcessAndResumeOnOtherRankCounts) {
  const Outcome one = RunJob(TinyTrain(dir_ / "one", 3), dir_ / "one.log");
  ASSERT_EQ(one.status, 0) << one.log;
  const Outcome two = RunJob(MpiTrain(2, dir_ / "two", 3), dir_ / "two.log");
  ASSERT_EQ(two.status, 0) << two.log;
  EXPECT_NE(two.log.find("data-parallel: MPI, 2 ranks, 4 envs per rank"), std::string::npos)
      << two.log;

  const auto a = Weights(dir_ / "one/checkpoint.h5"), b = Weights(dir_ / "two/checkpoint.h5");
  ASSERT_EQ(a.size(), b.size());
  // The ranks' sums run in another order than one process's (minibatch gather, gradient and
  // moment reductions): float round-off, ~6e-8 measured after 3 iterations; 1e-5 leaves room
  // for a longer divergence of the physics without hiding a missing reduction (which moves
  // parameters by the learning rate, ~1e-3).
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT((a[i] - b[i]).cwiseAbs().maxCoeff(), 1e-5) << "parameter " << i;
  }
  const rl::CheckpointInfo info = rl::ReadCheckpointInfo((dir_ / "two/checkpoint.h5").string());
  EXPECT_EQ(info.iteration, 3);
  EXPECT_EQ(info.total_env_steps, 3 * 8 * 8);  // the job's steps, not one rank's
  // Rank 0 alone wrote the run directory: one header and 3 rows in metrics.csv.
  const std::string metrics = ReadAll((dir_ / "two/metrics.csv").string());
  EXPECT_EQ(std::count(metrics.begin(), metrics.end(), '\n'), 4) << metrics;

  // The single-process run continues on 2 ranks, the 2-rank run on 1.
  const Outcome resumed_on_two = RunJob(
      Join(Join({HMLOCO_MPIEXEC}, Mpirun(2)),
           {HMLOCO_BINARY, "train", "--resume", (dir_ / "one").string(), "--set",
            "ppo.max_iterations=4"}),
      dir_ / "resume2.log");
  ASSERT_EQ(resumed_on_two.status, 0) << resumed_on_two.log;
  EXPECT_EQ(rl::ReadCheckpointInfo((dir_ / "one/checkpoint.h5").string()).iteration, 4);
  const Outcome resumed_on_one =
      RunJob({HMLOCO_BINARY, "train", "--resume", (dir_ / "two").string(), "--set",
           "ppo.max_iterations=4"},
          dir_ / "resume1.log");
  ASSERT_EQ(resumed_on_one.status, 0) << resumed_on_one.log;
  EXPECT_EQ(rl::ReadCheckpointInfo((dir_ / "two/checkpoint.h5").string()).iteration, 4);
}

TEST_F(MpiTrainTest, RanksWithDifferentConfigsEndTheJobNamingTheRank) {
  // MPMD: rank 1 gets another seed.
  std::vector<std::string> args = Join({HMLOCO_MPIEXEC}, Mpirun(1));
  args = Join(args, TinyTrain(dir_ / "run", 1));
  args.push_back(":");
  args = Join(args, {"-np", "1"});
  args = Join(args, TinyTrain(dir_ / "run", 1));
  args = Join(args, {"--set", "env.seed=7"});
  const Outcome out = RunJob(args, dir_ / "mismatch.log");
  EXPECT_NE(out.status, 0);
  EXPECT_NE(out.log.find("rank 1's configuration"), std::string::npos) << out.log;
  EXPECT_LT(out.seconds, 60.0);
  EXPECT_FALSE(fs::exists(dir_ / "run/checkpoint.h5"));
}

TEST_F(MpiTrainTest, EnvsThatDoNotSplitOverTheRanksAreAnError) {
  const Outcome out = RunJob(MpiTrain(3, dir_ / "run", 1), dir_ / "split.log");
  EXPECT_NE(out.status, 0);
  EXPECT_NE(out.log.find("env.num_envs"), std::string::npos) << out.log;
  EXPECT_NE(out.log.find("do not split evenly over 3 ranks"), std::string::npos) << out.log;
  EXPECT_FALSE(fs::exists(dir_ / "run/checkpoint.h5"));
}

TEST_F(MpiTrainTest, OtherCommandsRefuseToRunAsSeveralRanks) {
  const Outcome out =
      RunJob(Join(Join({HMLOCO_MPIEXEC}, Mpirun(2)),
               {HMLOCO_BINARY, "eval", "--checkpoint",
                HMLOCO_SOURCE_DIR "/assets/policies/flat_walk.h5", "--episodes", "1"}),
          dir_ / "eval.log");
  EXPECT_NE(out.status, 0);
  EXPECT_NE(out.log.find("only `hmloco train` and `train-eds` run data-parallel"), std::string::npos) << out.log;
}

TEST_F(MpiTrainTest, AKilledRankEndsTheJobWithinSeconds) {
  setenv("OMP_WAIT_POLICY", "passive", 0);
  const fs::path log = dir_ / "kill.log";
  const pid_t mpirun = StartProcess(HMLOCO_MPIEXEC, Join(Mpirun(2), [&] {
                                      auto a = TinyTrain(dir_ / "run", 100000);
                                      return a;
                                    }()),
                                    log);
  ASSERT_GT(mpirun, 0);
  // Wait until both ranks train (rank 0 has written its first metrics row).
  const fs::path metrics = dir_ / "run/metrics.csv";
  for (int i = 0; i < 6000; ++i) {
    if (fs::exists(metrics) && ReadAll(metrics.string()).find("\n1,") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // The ranks are mpirun's children (one node): kill the last one.
  const std::string children = ReadAll("/proc/" + std::to_string(mpirun) + "/task/" +
                                        std::to_string(mpirun) + "/children");
  std::vector<pid_t> pids;
  for (size_t pos = 0; pos < children.size();) {
    const size_t end = children.find(' ', pos);
    const std::string token = children.substr(pos, end - pos);
    if (!token.empty()) pids.push_back(std::stoi(token));
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  ASSERT_EQ(pids.size(), 2u) << children << "\n" << ReadAll(log.string());
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(pids.back(), SIGKILL), 0);
  int status = WaitProcess(mpirun);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(status, 0) << ReadAll(log.string());
  EXPECT_LT(seconds, 15.0);
  // The surviving rank is gone too (or a zombie waiting for a reaper: no longer running).
  auto running = [](pid_t pid) {
    const std::string stat = ReadAll("/proc/" + std::to_string(pid) + "/stat");
    const size_t paren = stat.rfind(')');
    return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z';
  };
  for (int i = 0; i < 500 && running(pids.front()); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_FALSE(running(pids.front())) << "rank 0 (pid " << pids.front() << ") still runs";
}

TEST_F(MpiTrainTest, TrainEdsRunsAsTwoRanksAndRefusesABatchThatDoesNotSplit) {
  const std::string dataset = (dir_ / "tiny.h5").string();
  WriteTinyDataset(dataset);
  auto train_eds = [&](const std::string& out, int batch) {
    return Join(Join({HMLOCO_MPIEXEC}, Mpirun(2)),
                {HMLOCO_BINARY, "train-eds", "--dataset", dataset, "--modalities", "depth",
                 "--seq-len", "5", "--out", (dir_ / out).string(),
                 "--set", "eds.epochs=2", "--set", "eds.threads=1",
                 "--set", "eds.batch_size=" + std::to_string(batch),
                 "--set", "eds.model.fusion_dim=16", "--set", "eds.model.gru_hidden=16",
                 "--set", "eds.model.head_hidden=16",
                 "--set", "autoencoder.depth.downsample=2", "--set", "autoencoder.depth.latent_dim=8",
                 "--set", "autoencoder.depth.conv_channels=[4,4,4,4]"});
  };
  const Outcome ok = RunJob(train_eds("eds", 4), dir_ / "eds.log");
  ASSERT_EQ(ok.status, 0) << ok.log;
  EXPECT_NE(ok.log.find("data-parallel: MPI, 2 ranks, 2 sequences per rank"), std::string::npos)
      << ok.log;
  const std::string metrics = ReadAll((dir_ / "eds/metrics.csv").string());
  EXPECT_EQ(std::count(metrics.begin(), metrics.end(), '\n'), 3) << metrics;  // header + 2 epochs
  EXPECT_EQ(eds::EdsModel::Load((dir_ / "eds/eds_model.h5").string())->config().reconstructor.gru_hidden, 16);

  const Outcome odd = RunJob(train_eds("odd", 3), dir_ / "odd.log");
  EXPECT_NE(odd.status, 0);
  EXPECT_NE(odd.log.find("eds.batch_size"), std::string::npos) << odd.log;
  EXPECT_FALSE(fs::exists(dir_ / "odd"));
}

#else

TEST(MpiTrainTest, SkippedWithoutMpi) { GTEST_SKIP() << "built without MPI (HMLOCO_WITH_MPI)"; }

#endif

}  // namespace
}  // namespace hmloco::app
