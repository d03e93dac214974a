// hmloco average-policies on two snapshots of a tiny run: every tensor is the mean of the
// inputs', the mean of a policy with itself acts as the policy, the inputs are listed in the
// contract, and a policy of another contract, one with normalizers or a missing file is refused
// with its name while nothing is written.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "rl/checkpoint.h"
#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

// A tiny run of `config` with a snapshot after iteration 1 and the final checkpoint after 2.
void TrainTwoSnapshots(const std::string& config, const fs::path& dir,
                       const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"train", "--config",
                                   std::string(HMLOCO_SOURCE_DIR) + "/configs/train/" + config,
                                   "--run-dir", dir.string()};
  for (const std::string& s : TinyTrainSets()) args.push_back(s);
  for (const std::string& s : extra) args.push_back(s);
  for (const char* s : {"--set", "ppo.max_iterations=2", "--set", "runner.save_interval=1"}) {
    args.push_back(s);
  }
  ASSERT_EQ(RunHmloco(args), 0);
}

TEST(AveragePolicies, EveryTensorIsTheMeanAndTheInputsAreRecorded) {
  const fs::path dir = fs::temp_directory_path() / "hmloco_average_test";
  fs::remove_all(dir);
  TrainTwoSnapshots("terrain.yaml", dir / "run");
  const std::string a = (dir / "run" / "model_1.h5").string();
  const std::string b = (dir / "run" / "checkpoint.h5").string();
  const std::string out = (dir / "mean.h5").string();
  ASSERT_EQ(RunHmloco({"average-policies", "--out", out, a, b}), 0);

  rl::CheckpointInfo info_a, info_b, info_mean;
  auto pa = rl::LoadPolicy(a, &info_a);
  auto pb = rl::LoadPolicy(b, &info_b);
  auto mean = rl::LoadPolicy(out, &info_mean);
  const std::vector<nn::Param> ta = pa->Parameters(), tb = pb->Parameters(),
                               tm = mean->Parameters();
  ASSERT_EQ(tm.size(), ta.size());
  double largest_step = 0;  // the two snapshots differ, so the test means something
  for (size_t i = 0; i < tm.size(); ++i) {
    SCOPED_TRACE(tm[i].name);
    const Eigen::MatrixXf expected = 0.5f * (*ta[i].value + *tb[i].value);
    EXPECT_LT((*tm[i].value - expected).cwiseAbs().maxCoeff(), 1e-6f);
    largest_step = std::max<double>(largest_step,
                                    (*ta[i].value - *tb[i].value).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest_step, 1e-5);
  EXPECT_EQ(info_mean.contract.GetStrings("averaged_from"), (std::vector<std::string>{a, b}));
  EXPECT_EQ(info_mean.iteration, info_b.iteration);
  EXPECT_EQ(info_mean.total_env_steps, info_b.total_env_steps);
  fs::remove_all(dir);
}

TEST(AveragePolicies, ThePolicyAveragedWithItselfActsAsThePolicy) {
  const fs::path dir = fs::temp_directory_path() / "hmloco_average_self_test";
  fs::remove_all(dir);
  TrainTwoSnapshots("terrain.yaml", dir / "run");
  const std::string a = (dir / "run" / "checkpoint.h5").string();
  const std::string out = (dir / "self.h5").string();
  ASSERT_EQ(RunHmloco({"average-policies", "--out", out, a, a}), 0);
  auto policy = rl::LoadPolicy(a);
  auto self = rl::LoadPolicy(out);
  const Eigen::MatrixXf obs = Eigen::MatrixXf::Random(policy->actor_obs_dim(), 5);
  const Eigen::MatrixXf expected = policy->ActInference(obs);
  EXPECT_LT((self->ActInference(obs) - expected).cwiseAbs().maxCoeff(), 1e-6f);
  fs::remove_all(dir);
}

TEST(AveragePolicies, AnotherPolicyOrAMissingFileIsRefusedByNameAndNothingIsWritten) {
  const fs::path dir = fs::temp_directory_path() / "hmloco_average_bad_test";
  fs::remove_all(dir);
  TrainTwoSnapshots("terrain.yaml", dir / "terrain");
  TrainTwoSnapshots("flat.yaml", dir / "flat");
  const std::string terrain = (dir / "terrain" / "checkpoint.h5").string();
  const std::string flat = (dir / "flat" / "checkpoint.h5").string();
  const std::string out = (dir / "mean.h5").string();

  const Outcome other = RunCapturing({"average-policies", "--out", out, terrain, flat});
  EXPECT_NE(other.rc, 0);
  EXPECT_NE(other.err.find(flat), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("contract key"), std::string::npos) << other.err;

  const std::string missing = (dir / "no_such.h5").string();
  const Outcome absent = RunCapturing({"average-policies", "--out", out, terrain, missing});
  EXPECT_NE(absent.rc, 0);
  EXPECT_NE(absent.err.find(missing), std::string::npos) << absent.err;

  const Outcome one = RunCapturing({"average-policies", "--out", out, terrain});
  EXPECT_NE(one.rc, 0);
  EXPECT_NE(one.err.find("two or more"), std::string::npos) << one.err;

  // Normalizer statistics are not averaged: such snapshots are refused, not half-averaged.
  TrainTwoSnapshots("terrain.yaml", dir / "normalized",
                    {"--set", "policy.actor_obs_normalization=true"});
  const std::string normalized = (dir / "normalized" / "checkpoint.h5").string();
  const std::string normalized_1 = (dir / "normalized" / "model_1.h5").string();
  const Outcome stats = RunCapturing({"average-policies", "--out", out, normalized_1, normalized});
  EXPECT_NE(stats.rc, 0);
  EXPECT_NE(stats.err.find(normalized_1), std::string::npos) << stats.err;
  EXPECT_NE(stats.err.find("normalization"), std::string::npos) << stats.err;

  // The output may not be one of the inputs (it would be overwritten while being read).
  const Outcome onto_input = RunCapturing({"average-policies", "--out", terrain, terrain, flat});
  EXPECT_NE(onto_input.rc, 0);
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmloco::app
