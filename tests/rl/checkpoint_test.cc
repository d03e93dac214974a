// Checkpoints: a round trip gives identical actions and restores the optimizer, normalizers,
// counters, rng and contract; a wrong shape gives an error naming the file; a stale .tmp left
// by a crash mid-save does not touch the previous checkpoint.
#include "rl/checkpoint.h"

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rl/testing/point_mass_env.h"

namespace hmloco::rl {
namespace {

namespace fs = std::filesystem;

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hmloco_checkpoint_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    env_config_.num_envs = 16;
    policy_.actor_hidden_dims = {16, 8};
    policy_.critic_hidden_dims = {8};
    policy_.actor_obs_normalization = true;
    policy_.critic_obs_normalization = true;
    ppo_.num_steps_per_env = 8;
    ppo_.max_iterations = 2;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  CheckpointContract Contract() const {
    CheckpointContract c;
    c.SetStrings("joint_names", {"left_hip", "right_hip"});
    c.SetVector("default_pose", {0.1, -0.2});
    c.SetDouble("control_dt", 0.02);
    c.SetString("obs.terms", "base_ang_vel,projected_gravity");
    return c;
  }

  fs::path dir_;
  testing::PointMassConfig env_config_;
  ActorCriticConfig policy_;
  PpoConfig ppo_;
};

TEST_F(CheckpointTest, RoundTripGivesIdenticalActionsAndState) {
  testing::PointMassEnv env(env_config_);
  OnPolicyRunner runner(&env, policy_, ppo_, 3);
  runner.Learn();  // trained weights, normalizer stats and optimizer moments
  const std::string path = Path("model.h5");
  SaveRunnerCheckpoint(path, runner, "ppo:\n  clip_param: 0.2\n", "hmloco 0.1.0 test", Contract());
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  const Eigen::MatrixXf obs = env.policy_obs() * 3.0f;  // outside the seen range: clips too
  const Eigen::MatrixXf expected = runner.actor_critic().ActInference(obs);

  // Inference-only load builds the network from the file.
  CheckpointInfo info;
  std::unique_ptr<ActorCritic> policy = LoadPolicy(path, &info);
  EXPECT_EQ(policy->ActInference(obs), expected);
  EXPECT_EQ(info.iteration, 2);
  EXPECT_EQ(info.total_env_steps, 2 * 8 * 16);
  EXPECT_EQ(info.config_text, "ppo:\n  clip_param: 0.2\n");
  EXPECT_EQ(info.code_version, "hmloco 0.1.0 test");
  EXPECT_EQ(info.contract.GetStrings("joint_names"),
            (std::vector<std::string>{"left_hip", "right_hip"}));
  EXPECT_EQ(info.contract.GetVector("default_pose"), (std::vector<double>{0.1, -0.2}));
  EXPECT_DOUBLE_EQ(info.contract.GetDouble("control_dt"), 0.02);
  EXPECT_EQ(info.contract.GetString("obs.terms"), "base_ang_vel,projected_gravity");
  EXPECT_THROW(info.contract.GetDouble("joint_names"), std::runtime_error);

  // Resume: a fresh runner with the same config continues from the same state.
  testing::PointMassEnv env2(env_config_);
  OnPolicyRunner resumed(&env2, policy_, ppo_, /*seed=*/99);
  LoadRunnerCheckpoint(path, &resumed);
  EXPECT_EQ(resumed.iteration(), 2);
  EXPECT_EQ(resumed.total_env_steps(), runner.total_env_steps());
  EXPECT_EQ(resumed.ppo().learning_rate(), runner.ppo().learning_rate());
  EXPECT_EQ(resumed.ppo().optimizer().step_count(), runner.ppo().optimizer().step_count());
  EXPECT_EQ(resumed.rng(), runner.rng());
  EXPECT_EQ(resumed.actor_critic().ActInference(obs), expected);
  EXPECT_EQ(resumed.actor_critic().actor_normalizer()->mean(),
            runner.actor_critic().actor_normalizer()->mean());
  EXPECT_EQ(resumed.actor_critic().critic_normalizer()->var(),
            runner.actor_critic().critic_normalizer()->var());
  std::vector<nn::Param> a = runner.actor_critic().Parameters();
  std::vector<nn::Param> b = resumed.actor_critic().Parameters();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(*a[i].value, *b[i].value) << a[i].name;
  // The budget counts from the start of the run: nothing left to do.
  resumed.Learn();
  EXPECT_EQ(resumed.iteration(), 2);
  resumed.set_max_iterations(3);
  resumed.Learn();
  EXPECT_EQ(resumed.iteration(), 3);
}

TEST_F(CheckpointTest, WrongShapeGivesAnErrorNamingTheFile) {
  testing::PointMassEnv env(env_config_);
  OnPolicyRunner runner(&env, policy_, ppo_, 3);
  const std::string path = Path("model.h5");
  SaveRunnerCheckpoint(path, runner, "", "", {});

  ActorCriticConfig wider = policy_;
  wider.actor_hidden_dims = {32, 8};
  ActorCritic other(4, 6, 2, wider, 0);
  try {
    LoadCheckpoint(path, &other, nullptr);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;  // starts with the file name
    EXPECT_NE(msg.find("actor_hidden_dims"), std::string::npos) << msg;
  }
  ActorCritic wrong_obs(5, 6, 2, policy_, 0);
  try {
    LoadCheckpoint(path, &wrong_obs, nullptr);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
    EXPECT_NE(msg.find("actor_obs_dim is 4"), std::string::npos) << msg;
  }
  // Not a checkpoint at all.
  std::ofstream(Path("junk.h5")) << "not hdf5";
  try {
    LoadPolicy(Path("junk.h5"));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(Path("junk.h5"), 0), 0u) << e.what();
  }
  EXPECT_THROW(LoadPolicy(Path("missing.h5")), std::runtime_error);
}

TEST_F(CheckpointTest, NormalizerSettingsOtherThanThisBuildsAreRefused) {
  testing::PointMassEnv env(env_config_);
  OnPolicyRunner runner(&env, policy_, ppo_, 3);
  const std::string path = Path("model.h5");
  SaveRunnerCheckpoint(path, runner, "", "", {});
  EXPECT_NO_THROW(LoadPolicy(path));
  {
    H5::H5File file(path, H5F_ACC_RDWR);
    H5::Group g = file.openGroup("normalizer").openGroup("actor_obs");
    g.removeAttr("epsilon");
    const H5::DataSpace scalar;
    const double other = 1e-8;
    g.createAttribute("epsilon", H5::PredType::NATIVE_DOUBLE, scalar)
        .write(H5::PredType::NATIVE_DOUBLE, &other);
  }
  try {
    LoadPolicy(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
    EXPECT_NE(msg.find("normalizer/actor_obs epsilon"), std::string::npos) << msg;
  }
}

TEST_F(CheckpointTest, CrashMidSaveKeepsThePreviousCheckpoint) {
  testing::PointMassEnv env(env_config_);
  OnPolicyRunner runner(&env, policy_, ppo_, 3);
  const std::string path = Path("model.h5");
  SaveRunnerCheckpoint(path, runner, "first", "", {});
  const Eigen::MatrixXf obs = env.policy_obs();
  const Eigen::MatrixXf first_actions = runner.actor_critic().ActInference(obs);

  // A save that died half-way leaves a truncated PATH.tmp and nothing else.
  {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    std::ofstream(path + ".tmp", std::ios::binary) << bytes.str().substr(0, bytes.str().size() / 2);
  }
  std::unique_ptr<ActorCritic> loaded = LoadPolicy(path);
  EXPECT_EQ(loaded->ActInference(obs), first_actions);
  EXPECT_EQ(ReadCheckpointInfo(path).config_text, "first");

  // The next save replaces the stale .tmp and the checkpoint.
  runner.Learn();
  SaveRunnerCheckpoint(path, runner, "second", "", {});
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(ReadCheckpointInfo(path).config_text, "second");
  EXPECT_EQ(LoadPolicy(path)->ActInference(obs), runner.actor_critic().ActInference(obs));

  // A save that cannot be written throws and leaves the checkpoint alone.
  EXPECT_THROW(SaveRunnerCheckpoint(Path("no_such_dir/model.h5"), runner, "", "", {}),
               std::runtime_error);
  EXPECT_EQ(ReadCheckpointInfo(path).config_text, "second");
}

}  // namespace
}  // namespace hmloco::rl
