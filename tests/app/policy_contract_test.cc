// The policy contract as written from the env: every key a deployer needs is there, and the
// fields that give the policy's inputs and outputs their meaning are compared term by term.
#include "app/policy_contract.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "app/config/app_config.h"
#include "app/env_factory.h"
#include "envs/model_checksum.h"
#include "tests/test_support.h"

namespace hmloco::app {
namespace {

std::unique_ptr<VecEnv> SmallEnv(const std::vector<std::string>& overrides = {}) {
  std::vector<std::string> sets = {"env.num_envs=1"};
  sets.insert(sets.end(), overrides.begin(), overrides.end());
  return MakeVecEnv(LoadAppConfig(testing::RepoPath("tests/data/env_small.yaml"), sets));
}

TEST(PolicyContract, DescribesTheControlLawTermsSceneCommandsResetAndModel) {
  const auto env = SmallEnv();
  const rl::CheckpointContract c = MakePolicyContract(*env);
  for (const char* key :
       {"joint_names", "default_joint_pos", "kp", "kd", "torque_limit", "action", "control_law",
        "action_scale", "physics_dt", "decimation", "control_hz", "robot.mjcf", "robot.base_body",
        "model_checksum", "obs.policy.terms", "obs.policy.term_definitions",
        "obs.policy.term_formula", "scene.solver", "scene.cone", "scene.iterations",
        "scene.terrain_friction", "scene.terrain_condim", "commands.vx_range",
        "commands.wz_range", "episode_length_s", "reset.spawn_height", "reset.state",
        "terminations.max_tilt"}) {
    EXPECT_TRUE(c.values().count(key)) << key;
  }
  const auto& terms = std::get<std::vector<std::string>>(c.values().at("obs.policy.terms"));
  const auto& definitions =
      std::get<std::vector<std::string>>(c.values().at("obs.policy.term_definitions"));
  ASSERT_EQ(terms.size(), definitions.size());
  for (const std::string& d : definitions) EXPECT_FALSE(d.empty());
  const auto& limits = std::get<std::vector<double>>(c.values().at("torque_limit"));
  EXPECT_EQ(static_cast<int>(limits.size()), env->action_dim());
  EXPECT_EQ(std::get<std::string>(c.values().at("model_checksum")), env->spec().model_checksum);
  // A policy's own env matches itself.
  EXPECT_TRUE(ContractMismatches(c, c).empty());
}

TEST(PolicyContract, NamesAnotherRobotModelAndTorqueLimits) {
  const auto env = SmallEnv();
  const rl::CheckpointContract env_contract = MakePolicyContract(*env);
  rl::CheckpointContract policy = env_contract;
  const std::string other_robot = std::string(kRobotModelChecksumScheme) + ":0000000000000000";
  policy.SetString("model_checksum", other_robot);
  std::vector<double> limits = std::get<std::vector<double>>(env_contract.values().at("torque_limit"));
  limits[3] *= 0.5;
  policy.SetVector("torque_limit", limits);
  const std::vector<std::string> mismatches = ContractMismatches(policy, env_contract);
  ASSERT_EQ(mismatches.size(), 2u);
  EXPECT_NE(mismatches[0].find("torque_limit"), std::string::npos) << mismatches[0];
  EXPECT_NE(mismatches[1].find("model_checksum is '" + other_robot + "' in the policy"),
            std::string::npos) << mismatches[1];
  // A checksum of another scheme hashes other arrays: not compared.
  rl::CheckpointContract older_scheme = env_contract;
  older_scheme.SetString("model_checksum", "fnv1a64:0123456789abcdef");
  EXPECT_TRUE(ContractMismatches(older_scheme, env_contract).empty());
  // A file written before these keys existed is not compared on them.
  rl::CheckpointContract old_file;
  for (const auto& [key, value] : env_contract.values()) {
    if (key == "model_checksum" || key == "torque_limit") continue;
    if (const auto* v = std::get_if<std::string>(&value)) old_file.SetString(key, *v);
    if (const auto* v = std::get_if<double>(&value)) old_file.SetDouble(key, *v);
    if (const auto* v = std::get_if<std::vector<double>>(&value)) old_file.SetVector(key, *v);
    if (const auto* v = std::get_if<std::vector<std::string>>(&value)) old_file.SetStrings(key, *v);
  }
  EXPECT_TRUE(ContractMismatches(old_file, env_contract).empty());
}

TEST(PolicyContract, TwoSwappedTermsOfEqualSizeAreNamed) {
  const auto env = SmallEnv();
  const rl::CheckpointContract env_contract = MakePolicyContract(*env);
  rl::CheckpointContract policy = env_contract;
  auto terms = std::get<std::vector<std::string>>(env_contract.values().at("obs.policy.terms"));
  std::vector<int> three;
  for (size_t i = 0; i < terms.size(); ++i) {
    if (terms[i] == "base_ang_vel" || terms[i] == "projected_gravity") three.push_back(int(i));
  }
  ASSERT_EQ(three.size(), 2u);
  std::swap(terms[three[0]], terms[three[1]]);
  policy.SetStrings("obs.policy.terms", terms);
  const std::vector<std::string> mismatches = ContractMismatches(policy, env_contract);
  ASSERT_FALSE(mismatches.empty());
  EXPECT_EQ(mismatches[0].rfind("obs.policy.terms is [", 0), 0u) << mismatches[0];
}

}  // namespace
}  // namespace hmloco::app
