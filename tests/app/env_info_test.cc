// env-info: the spec of the env built from configs/env/default.yaml (dimensions, slices, grid,
// reward terms checked against the YAML itself), and the JSON printed by the real binary.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "app/config/app_config.h"
#include "app/env_factory.h"
#include "tests/envs/env_test_config.h"

namespace hmloco::app {
namespace {

// The non-zero reward weights of a YAML file's `rewards:` section, read with yaml-cpp directly.
std::map<std::string, double> YamlRewardWeights(const std::string& path) {
  std::map<std::string, double> weights;
  for (const auto& kv : YAML::LoadFile(path)["rewards"]) {
    const double w = kv.second.IsScalar() ? kv.second.as<double>() : kv.second["weight"].as<double>();
    if (w != 0.0) weights[kv.first.as<std::string>()] = w;
  }
  return weights;
}

int SliceSum(const std::vector<ObservationSlice>& slices) {
  int sum = 0;
  for (const auto& s : slices) sum += s.size;
  return sum;
}

TEST(EnvInfo, DefaultConfigSpec) {
  const AppConfig config = LoadAppConfig(DefaultEnvConfigPath(), {"env.num_envs=2"});
  const auto env = MakeVecEnv(config);
  const EnvSpec& spec = env->spec();
  EXPECT_EQ(spec.num_envs, 2);
  EXPECT_EQ(spec.action_dim, 23);
  std::vector<std::string> joints;
  for (const auto& j : hmloco::testing::G1Joints()) joints.push_back(j.name);
  EXPECT_EQ(spec.joint_names, joints);
  EXPECT_EQ(spec.heightmap_grid.nx, 15);
  EXPECT_EQ(spec.heightmap_grid.ny, 11);
  EXPECT_EQ(spec.heightmap_grid.num_points(), 165);
  EXPECT_NEAR(spec.heightmap_grid.resolution, 0.07, 1e-12);
  EXPECT_TRUE(spec.heightmap_enabled);
  EXPECT_EQ(spec.heightmap_source, "ground_truth");
  // policy: ang vel, gravity, command (3 each), joint pos, joint vel, last action (23 each),
  // heightmap; critic: + base lin vel, ground-truth heightmap.
  EXPECT_EQ(spec.policy_obs_dim, SliceSum(spec.policy_slices));
  EXPECT_EQ(spec.critic_obs_dim, SliceSum(spec.critic_slices));
  EXPECT_EQ(spec.policy_obs_dim, 9 + 3 * 23 + 165);
  EXPECT_EQ(spec.critic_obs_dim, 12 + 3 * 23 + 165);
  EXPECT_EQ(spec.policy_slices.back().name, "heightmap");
  EXPECT_EQ(spec.critic_slices.back().name, "heightmap_gt");

  const std::map<std::string, double> expected = YamlRewardWeights(DefaultEnvConfigPath());
  std::map<std::string, double> active;
  ASSERT_EQ(spec.reward_names.size(), spec.reward_weights.size());
  for (size_t i = 0; i < spec.reward_names.size(); ++i) {
    active[spec.reward_names[i]] = spec.reward_weights[i];
  }
  EXPECT_EQ(active, expected);
  EXPECT_EQ(active.count("lin_vel_z_l2"), 0u);  // weight 0 in the YAML: inactive

  EXPECT_EQ(spec.terrain.mode, "curriculum");
  EXPECT_EQ(spec.terrain.num_levels, 10);
  EXPECT_EQ(spec.terrain.types.size(), 7u);
  EXPECT_EQ(spec.terrain.types, config.env.terrain.types);
  EXPECT_NEAR(spec.step_dt, 0.02, 1e-12);
  EXPECT_EQ(spec.decimation, 4);
  EXPECT_EQ(spec.max_episode_steps, 1000);
  // 10 levels x 8 m + 2 x 2 m border at 0.05 m along x, 7 types along y: cells + 1.
  EXPECT_EQ(spec.terrain.hfield_cols, 84 * 20 + 1);
  EXPECT_EQ(spec.terrain.hfield_rows, 60 * 20 + 1);

  // The blind variant of the same config: the policy loses the 165 heightmap values only.
  const auto blind = MakeVecEnv(LoadAppConfig(DefaultEnvConfigPath(),
                                              {"env.num_envs=2", "heightmap.enabled=false",
                                               "terrain.mode=plane"}));
  EXPECT_EQ(blind->spec().policy_obs_dim, spec.policy_obs_dim - 165);
  EXPECT_EQ(blind->spec().critic_obs_dim, spec.critic_obs_dim);
  EXPECT_FALSE(blind->spec().heightmap_enabled);
}

#ifdef HMLOCO_BINARY
struct CommandResult {
  int status = -1;
  std::string out;
};

CommandResult RunBinary(const std::string& args) {
  CommandResult r;
  const std::string command = std::string(HMLOCO_BINARY) + " " + args;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(EnvInfoBinary, JsonHasTheDocumentedKeys) {
  const CommandResult r = RunBinary("env-info --json --set env.num_envs=2 2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"action_dim", "policy_obs_dim", "critic_obs_dim", "heightmap",
                          "reward_terms", "num_envs", "joint_names", "observations", "terrain"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["num_envs"], 2);
  EXPECT_EQ(j["action_dim"], 23);
  for (const char* key : {"nx", "ny", "num_points", "resolution"}) {
    EXPECT_TRUE(j["heightmap"].contains(key)) << key;
  }
  EXPECT_EQ(j["heightmap"]["nx"], 15);
  EXPECT_EQ(j["heightmap"]["ny"], 11);
  EXPECT_EQ(j["heightmap"]["num_points"], 165);
  EXPECT_NEAR(j["heightmap"]["resolution"].get<double>(), 0.07, 1e-12);

  // The same numbers as the library's spec.
  const auto env = MakeVecEnv(LoadAppConfig(DefaultEnvConfigPath(), {"env.num_envs=2"}));
  const EnvSpec& spec = env->spec();
  EXPECT_EQ(j["policy_obs_dim"], spec.policy_obs_dim);
  EXPECT_EQ(j["critic_obs_dim"], spec.critic_obs_dim);
  ASSERT_TRUE(j["reward_terms"].is_object());
  EXPECT_EQ(j["reward_terms"].size(), spec.reward_names.size());
  for (size_t i = 0; i < spec.reward_names.size(); ++i) {
    EXPECT_EQ(j["reward_terms"][spec.reward_names[i]].get<double>(), spec.reward_weights[i]);
  }
  int offset = 0;
  for (const auto& slice : j["observations"]["policy"]) {
    EXPECT_EQ(slice["offset"], offset);
    offset += slice["size"].get<int>();
  }
  EXPECT_EQ(offset, spec.policy_obs_dim);

  // Repeated --set options all apply; the grid follows the config.
  const CommandResult two = RunBinary(
      "env-info --json --set env.num_envs=3 --set heightmap.resolution=0.1 2>/dev/null");
  ASSERT_EQ(two.status, 0) << two.out;
  const nlohmann::json k = nlohmann::json::parse(two.out);
  EXPECT_EQ(k["num_envs"], 3);
  EXPECT_EQ(k["heightmap"]["nx"], 11);  // 0.98 / 0.1 -> 10 cells
  EXPECT_EQ(k["heightmap"]["ny"], 8);   // 0.70 / 0.1 -> 7 cells
  EXPECT_EQ(k["heightmap"]["num_points"], 88);
  EXPECT_EQ(k["policy_obs_dim"], spec.policy_obs_dim - 165 + 88);
}

// --fields lists every key of the tables with its range and meaning, and the default beside a
// value that differs; --yaml writes every field, and reads back to the same listing.
TEST(EnvInfoBinary, FieldsListEveryKeyAndYamlReadsBack) {
  const CommandResult fields = RunBinary("env-info --fields --set terrain.step_max=0.15 2>&1");
  ASSERT_EQ(fields.status, 0) << fields.out;
  for (const char* part : {"terrain.step_max", "0.15  (default 0.23)", "[0, 1]", "stair riser",
                           "sim.solver", "newton | cg | pgs", "ppo.desired_kl",
                           "observations.critic.noise", "runner.max_wall_clock_s"}) {
    EXPECT_NE(fields.out.find(part), std::string::npos) << part << " missing in:\n" << fields.out;
  }
  const CommandResult yaml = RunBinary("env-info --yaml --set terrain.step_max=0.15 2>/dev/null");
  ASSERT_EQ(yaml.status, 0) << yaml.out;
  const std::string path = ::testing::TempDir() + "hmloco_env_info_yaml.yaml";
  { std::ofstream(path) << yaml.out; }
  const CommandResult again = RunBinary("env-info --fields --config " + path + " 2>&1");
  ASSERT_EQ(again.status, 0) << again.out;
  // The env sections match; the learning sections are not in --yaml (defaults on both sides).
  EXPECT_EQ(again.out, fields.out);
}

TEST(EnvInfoBinary, ConfigErrorsExitNonZeroNamingTheSource) {
  const CommandResult unknown = RunBinary("env-info --set terrain.num_levle=2 2>&1");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.out.find("--set terrain.num_levle=2"), std::string::npos) << unknown.out;
  EXPECT_NE(unknown.out.find("unknown key"), std::string::npos) << unknown.out;
  const CommandResult type = RunBinary("env-info --set 'terrain.types=[flat,lava]' 2>&1");
  EXPECT_EQ(type.status, 2);
  EXPECT_NE(type.out.find("lava"), std::string::npos) << type.out;
  const CommandResult missing = RunBinary("env-info --config /nonexistent.yaml 2>&1");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("/nonexistent.yaml"), std::string::npos) << missing.out;
}
#endif

}  // namespace
}  // namespace hmloco::app
