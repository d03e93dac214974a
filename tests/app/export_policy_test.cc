// export-policy keeps what eval / render need (weights, contract, config, counters) and drops the
// optimizer state: the exported policy acts exactly like the checkpoint's and is smaller.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "rl/checkpoint.h"
#include "rl/ppo.h"
#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

int Cli(std::vector<std::string> args) { return RunHmloco(std::move(args)); }

TEST(ExportPolicy, KeepsThePolicyAndDropsTheOptimizer) {
  const fs::path dir = fs::temp_directory_path() / "hmloco_export_policy_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string full = (dir / "checkpoint.h5").string();
  const std::string small = (dir / "policy.h5").string();

  ActorCriticConfig config;
  config.actor_hidden_dims = {32, 16};
  config.critic_hidden_dims = {32, 16};
  ActorCritic ac(7, 9, 3, config, 5);
  rl::PpoConfig ppo_config;
  rl::Ppo ppo(&ac, ppo_config);
  rl::CheckpointInfo info;
  info.iteration = 12;
  info.total_env_steps = 3456;
  info.rng_state = "1 2 3";
  info.config_text = "env:\n  num_envs: 4\n";
  info.contract.SetStrings("joint_names", {"a", "b", "c"});
  rl::SaveCheckpoint(full, ac, &ppo, info);

  // This checkpoint's config builds no env of its size: the stored contract as it is.
  ASSERT_EQ(Cli({"export-policy", "--checkpoint", full, "--out", small, "--keep-contract"}), 0);
  EXPECT_LT(fs::file_size(small), fs::file_size(full));

  rl::CheckpointInfo exported;
  std::unique_ptr<ActorCritic> policy = rl::LoadPolicy(small, &exported);
  EXPECT_EQ(exported.iteration, 12);
  EXPECT_EQ(exported.total_env_steps, 3456);
  EXPECT_EQ(exported.config_text, info.config_text);
  EXPECT_EQ(exported.contract.GetStrings("joint_names"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(exported.rng_state.empty());

  std::mt19937_64 rng(3);
  std::normal_distribution<float> normal;
  Eigen::MatrixXf obs(7, 5);
  for (Eigen::Index i = 0; i < obs.size(); ++i) obs.data()[i] = normal(rng);
  const Eigen::MatrixXf expected = ac.ActInference(obs);
  EXPECT_EQ(policy->ActInference(obs), expected);
  EXPECT_EQ(policy->log_std(), ac.log_std());

  // Resuming needs the optimizer: loading it from the exported file names the file.
  ActorCritic target(7, 9, 3, config, 6);
  rl::Ppo target_ppo(&target, ppo_config);
  try {
    rl::LoadCheckpoint(small, &target, &target_ppo);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(small), std::string::npos) << e.what();
  }
  // --out may not overwrite the checkpoint it reads.
  EXPECT_NE(Cli({"export-policy", "--checkpoint", full, "--out", full}), 0);
  // Without --keep-contract the contract is written anew from the config, which must fit.
  EXPECT_NE(Cli({"export-policy", "--checkpoint", full, "--out", small}), 0);
  fs::remove_all(dir);
}

TEST(ExportPolicy, WritesTheContractAnewFromTheCheckpointsConfig) {
  const fs::path dir = fs::temp_directory_path() / "hmloco_export_policy_refresh_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The shipped flat walker as a file written before model_checksum and torque_limit existed.
  const std::string shipped = std::string(HMLOCO_SOURCE_DIR) + "/assets/policies/flat_walk.h5";
  rl::CheckpointInfo before, after;
  const auto original = rl::LoadPolicy(shipped, &before);
  rl::CheckpointInfo older = before;
  older.contract = rl::CheckpointContract();
  for (const auto& [key, value] : before.contract.values()) {
    if (key == "model_checksum" || key == "torque_limit" || key == "contract_written_by") continue;
    if (const auto* v = std::get_if<std::string>(&value)) older.contract.SetString(key, *v);
    if (const auto* v = std::get_if<double>(&value)) older.contract.SetDouble(key, *v);
    if (const auto* v = std::get_if<std::vector<double>>(&value)) older.contract.SetVector(key, *v);
    if (const auto* v = std::get_if<std::vector<std::string>>(&value)) older.contract.SetStrings(key, *v);
  }
  const std::string old_file = (dir / "older.h5").string(), out = (dir / "policy.h5").string();
  rl::SaveCheckpoint(old_file, *original, nullptr, older);
  ASSERT_EQ(Cli({"export-policy", "--checkpoint", old_file, "--out", out}), 0);
  const auto exported = rl::LoadPolicy(out, &after);
  before = older;
  // Every stored key keeps its value (the refresh adds, it does not reinterpret); prose (a
  // string with a space: the control law's or a term's wording) may be reworded...
  auto is_prose = [](const rl::CheckpointContract::Value& v) {
    const auto* text = std::get_if<std::string>(&v);
    const auto* texts = std::get_if<std::vector<std::string>>(&v);
    return (text && text->find(' ') != std::string::npos) ||
           (texts && !texts->empty() && texts->front().find(' ') != std::string::npos);
  };
  for (const auto& [key, value] : before.contract.values()) {
    ASSERT_TRUE(after.contract.Has(key)) << key;
    if (!is_prose(value)) EXPECT_EQ(after.contract.values().at(key), value) << key;
  }
  // ... the current code's keys are added ...
  for (const char* key : {"model_checksum", "torque_limit", "contract_written_by",
                          "obs.policy.term_definitions",
                          "scene.terrain_friction", "reset.state", "commands.vx_range"}) {
    EXPECT_TRUE(after.contract.Has(key)) << key;
  }
  // ... and the policy is the same.
  Eigen::MatrixXf obs = Eigen::MatrixXf::Random(original->actor_obs_dim(), 4);
  EXPECT_EQ(exported->ActInference(obs), original->ActInference(obs));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmloco::app
