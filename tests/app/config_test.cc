// The YAML config system: composition by `defaults`, --set overrides, error messages that name
// the file (or --set), the YAML path and the value, constructor errors re-thrown with the file,
// missing files, syntax errors, include cycles, and Dump() round trips.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/config/app_config.h"
#include "app/config/config_reader.h"
#include "app/config/env_config_loader.h"
#include "app/config/yaml_document.h"
#include "app/env_factory.h"
#include "tests/envs/env_test_config.h"
#include "tests/test_support.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;
using hmloco::testing::RepoPath;

// Config files written for one test, in a per-process temporary folder.
std::string WriteConfig(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("hmloco_config_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// The message of the ConfigFileError that loading throws (fails the test if none).
std::string Describe(const EnvConfig& c);

std::string LoadError(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    LoadAppConfig(path, overrides);
  } catch (const ConfigFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "loading " << path << " gave no error";
  return "";
}

void ExpectMentions(const std::string& message, const std::vector<std::string>& parts) {
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' missing in: " << message;
  }
}

const RewardTermConfig* FindReward(const EnvConfig& c, const std::string& name) {
  for (const auto& r : c.rewards) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

TEST(ConfigComposition, ChildOverridesParentAndMapsDeepMerge) {
  const std::string child = RepoPath("tests/data/config_child.yaml");
  const AppConfig c = LoadAppConfig(child, {});
  EXPECT_EQ(c.env.num_envs, 4);                 // child
  EXPECT_EQ(c.env.seed, 3);                     // parent, same map
  EXPECT_EQ(c.env.terrain.num_levels, 3);       // parent
  EXPECT_EQ(c.env.terrain.tile_size, 6.0);      // parent
  EXPECT_EQ(c.env.terrain.types, std::vector<std::string>{"boxes"});  // lists are replaced
  EXPECT_EQ(c.env.terrain.resolution, TerrainConfig().resolution);   // in no file: default
  ASSERT_EQ(c.env.rewards.size(), 3u);
  const RewardTermConfig* track = FindReward(c.env, "track_lin_vel_xy_exp");
  ASSERT_NE(track, nullptr);
  EXPECT_EQ(track->weight, 1.0);                // parent
  EXPECT_EQ(track->params.at("std"), 0.25);     // child
  ASSERT_NE(FindReward(c.env, "feet_slide"), nullptr);
  EXPECT_EQ(FindReward(c.env, "feet_slide")->weight, -0.1);
  const RewardTermConfig* air = FindReward(c.env, "feet_air_time");
  ASSERT_NE(air, nullptr);
  EXPECT_EQ(air->weight, 0.5);
  EXPECT_EQ(air->params.at("threshold"), 0.3);
  // Origins: each value knows its file.
  EXPECT_EQ(fs::path(c.doc.OriginOf("env.num_envs")).filename(), "config_child.yaml");
  EXPECT_EQ(fs::path(c.doc.OriginOf("env.seed")).filename(), "config_base.yaml");
  EXPECT_EQ(fs::path(c.doc.OriginOf("terrain.types[0]")).filename(), "config_child.yaml");
  EXPECT_EQ(fs::path(c.doc.OriginOf("rewards.feet_slide")).filename(), "config_base.yaml");
  EXPECT_EQ(fs::path(c.doc.OriginOf("rewards.track_lin_vel_xy_exp.std")).filename(),
            "config_child.yaml");
  EXPECT_EQ(fs::path(c.doc.OriginOf("rewards.track_lin_vel_xy_exp.weight")).filename(),
            "config_base.yaml");
}

TEST(ConfigComposition, DefaultYamlMatchesTheTestsCopyOfItsEssentials) {
  // tests/envs build the env from testing::SmallEnvConfig(), a C++ copy of the default YAML's
  // joints, rewards and observation groups: keep the two equal.
  const AppConfig c = LoadAppConfig(DefaultEnvConfigPath(), {});
  const EnvConfig copy = hmloco::testing::SmallEnvConfig();
  ASSERT_EQ(c.env.robot.joints.size(), copy.robot.joints.size());
  for (size_t i = 0; i < copy.robot.joints.size(); ++i) {
    EXPECT_EQ(c.env.robot.joints[i].name, copy.robot.joints[i].name);
    EXPECT_EQ(c.env.robot.joints[i].default_pos, copy.robot.joints[i].default_pos) << i;
    EXPECT_EQ(c.env.robot.joints[i].kp, copy.robot.joints[i].kp) << i;
    EXPECT_EQ(c.env.robot.joints[i].kd, copy.robot.joints[i].kd) << i;
  }
  ASSERT_EQ(c.env.rewards.size(), copy.rewards.size());
  for (size_t i = 0; i < copy.rewards.size(); ++i) {
    EXPECT_EQ(c.env.rewards[i].name, copy.rewards[i].name);
    EXPECT_EQ(c.env.rewards[i].term, copy.rewards[i].term) << c.env.rewards[i].name;
    EXPECT_EQ(c.env.rewards[i].weight, copy.rewards[i].weight) << c.env.rewards[i].name;
    EXPECT_EQ(c.env.rewards[i].params, copy.rewards[i].params) << c.env.rewards[i].name;
    EXPECT_EQ(c.env.rewards[i].string_params, copy.rewards[i].string_params);
  }
  for (auto [yaml, cpp] : {std::pair{&c.env.policy_obs, &copy.policy_obs},
                           std::pair{&c.env.critic_obs, &copy.critic_obs}}) {
    EXPECT_EQ(yaml->noise, cpp->noise);
    EXPECT_EQ(yaml->history, cpp->history);
    ASSERT_EQ(yaml->terms.size(), cpp->terms.size());
    for (size_t i = 0; i < cpp->terms.size(); ++i) {
      EXPECT_EQ(yaml->terms[i].name, cpp->terms[i].name);
      EXPECT_EQ(yaml->terms[i].scale, cpp->terms[i].scale) << cpp->terms[i].name;
      EXPECT_EQ(yaml->terms[i].noise, cpp->terms[i].noise) << cpp->terms[i].name;
      EXPECT_EQ(yaml->terms[i].clip, cpp->terms[i].clip) << cpp->terms[i].name;
    }
  }
  EXPECT_EQ(c.env.commands.vx_min, copy.commands.vx_min);
}

TEST(ConfigOverrides, ScalarListNestedAndNewKeys) {
  const std::string child = RepoPath("tests/data/config_child.yaml");
  const AppConfig c = LoadAppConfig(
      child, {"env.num_envs=2", "terrain.types=[flat, stairs_up]",
              "rewards.track_lin_vel_xy_exp.std=0.75", "heightmap.noise.std=0.02",
              "rewards.feet_slide=-0.3", "commands.heading_mode=true"});
  EXPECT_EQ(c.env.num_envs, 2);
  EXPECT_EQ(c.env.seed, 3);  // untouched sibling
  EXPECT_EQ(c.env.terrain.types, (std::vector<std::string>{"flat", "stairs_up"}));
  EXPECT_EQ(FindReward(c.env, "track_lin_vel_xy_exp")->params.at("std"), 0.75);
  EXPECT_EQ(FindReward(c.env, "track_lin_vel_xy_exp")->weight, 1.0);  // sibling kept
  EXPECT_EQ(c.env.heightmap.noise.std, 0.02);
  EXPECT_EQ(FindReward(c.env, "feet_slide")->weight, -0.3);
  EXPECT_TRUE(c.env.commands.heading_mode);
  EXPECT_EQ(c.doc.OriginOf("env.num_envs"), "--set env.num_envs=2");
  // The last override wins.
  EXPECT_EQ(LoadAppConfig(child, {"env.num_envs=2", "env.num_envs=5"}).env.num_envs, 5);

  // A key nobody reads is rejected, naming --set, the path and the value.
  ExpectMentions(LoadError(child, {"terrain.num_levle=3"}),
                 {"--set terrain.num_levle=3", "terrain.num_levle", "unknown key", "3"});
  ExpectMentions(LoadError(child, {"trainer.lr=0.1"}), {"--set trainer.lr=0.1", "trainer"});
  // Range and type errors of a --set value.
  ExpectMentions(LoadError(child, {"env.num_envs=0"}),
                 {"--set env.num_envs=0", "env.num_envs", "'0'", "out of range"});
  ExpectMentions(LoadError(child, {"sim.dt=fast"}), {"--set sim.dt=fast", "sim.dt", "'fast'"});
  // --set does not index lists: such a key is rejected, never ignored.
  ExpectMentions(LoadError(child, {"robot.joints[0].kp=90"}),
                 {"--set robot.joints[0].kp=90", "robot.joints[0]", "unknown key"});
  // Malformed assignments.
  ExpectMentions(LoadError(child, {"env.num_envs"}), {"--set env.num_envs", "dotted.key=value"});
  ExpectMentions(LoadError(child, {"env..num_envs=2"}), {"--set env..num_envs=2", "empty"});
  ExpectMentions(LoadError(child, {"=2"}), {"--set =2"});
}

TEST(ConfigErrors, UnknownKeyWrongTypeOutOfRangeNameFilePathAndValue) {
  const std::string base = RepoPath("tests/data/config_base.yaml");
  const std::string unknown =
      WriteConfig("unknown_key.yaml", "defaults: [" + base + "]\nterrain:\n  num_levle: 7\n");
  ExpectMentions(LoadError(unknown), {"unknown_key.yaml", "terrain.num_levle", "7", "unknown key"});
  const std::string top = WriteConfig("unknown_section.yaml", "envs:\n  num_envs: 7\n");
  ExpectMentions(LoadError(top), {"unknown_section.yaml", "envs", "unknown key"});

  const std::string wrong_type = WriteConfig("wrong_type.yaml", "env:\n  num_envs: many\n");
  ExpectMentions(LoadError(wrong_type),
                 {"wrong_type.yaml", "env.num_envs", "'many'", "expected an integer"});
  const std::string not_a_list = WriteConfig("not_a_list.yaml", "terrain:\n  types: flat\n");
  ExpectMentions(LoadError(not_a_list), {"not_a_list.yaml", "terrain.types", "'flat'", "list"});
  const std::string not_a_map = WriteConfig("not_a_map.yaml", "sim: 3\n");
  ExpectMentions(LoadError(not_a_map), {"not_a_map.yaml", "sim", "'3'", "mapping"});
  const std::string bad_bool = WriteConfig("bad_bool.yaml", "heightmap:\n  enabled: maybe\n");
  ExpectMentions(LoadError(bad_bool), {"bad_bool.yaml", "heightmap.enabled", "'maybe'"});
  const std::string bad_choice = WriteConfig("bad_choice.yaml", "sim:\n  solver: simplex\n");
  ExpectMentions(LoadError(bad_choice), {"bad_choice.yaml", "sim.solver", "simplex", "newton"});

  const std::string range = WriteConfig("range.yaml", "sim:\n  decimation: 0\n");
  ExpectMentions(LoadError(range), {"range.yaml", "sim.decimation", "'0'", "out of range"});
  const std::string range2 = WriteConfig("range2.yaml", "commands:\n  standing_share: 1.5\n");
  ExpectMentions(LoadError(range2), {"range2.yaml", "commands.standing_share", "'1.5'"});

  // A run name that would put the run outside runs/.
  const std::string escape = WriteConfig("escape.yaml", "runner:\n  name: ../../x\n");
  ExpectMentions(LoadError(escape), {"escape.yaml", "runner.name", "../../x", "without '/'"});

  // Inside lists: the element's path and the file of the list.
  const std::string term = WriteConfig(
      "obs_term.yaml",
      "observations:\n  policy:\n    terms:\n      - {name: base_ang_vel}\n"
      "      - {name: joint_vel, scael: 0.05}\n");
  ExpectMentions(LoadError(term),
                 {"obs_term.yaml", "observations.policy.terms[1].scael", "'0.05'", "unknown key"});
  const std::string reward = WriteConfig(
      "reward_weight.yaml", "rewards:\n  feet_slide: {weight: heavy}\n");
  ExpectMentions(LoadError(reward), {"reward_weight.yaml", "rewards.feet_slide.weight", "'heavy'"});

  // An error in a parent file names the parent, even when loaded through a child.
  const std::string parent = WriteConfig("bad_parent.yaml", "env:\n  seed: -4\n");
  const std::string child =
      WriteConfig("good_child.yaml", "defaults: [bad_parent.yaml]\nenv:\n  num_envs: 2\n");
  const std::string message = LoadError(child);
  ExpectMentions(message, {"bad_parent.yaml", "env.seed", "'-4'"});
  EXPECT_EQ(message.find("good_child.yaml"), std::string::npos) << message;
}

TEST(ConfigErrors, CrossFieldChecksAndSizeBoundsNameTheKey) {
  const std::string env = DefaultEnvConfigPath();
  // A joint listed twice would get two actions.
  const std::string twice = WriteConfig(
      "joint_twice.yaml", "defaults: [" + env + "]\nrobot:\n  joints:\n"
      "    - {name: left_knee, default_pos: 0.3, kp: 150, kd: 4}\n"
      "    - {name: left_knee, default_pos: 0.3, kp: 150, kd: 4}\n");
  ExpectMentions(LoadError(twice),
                 {"joint_twice.yaml", "robot.joints[1].name", "left_knee", "twice", "joints[0]"});
  // A grid that would exhaust memory, and one that reads outside the terrain.
  ExpectMentions(LoadError(env, {"heightmap.resolution=0.002"}),
                 {"--set heightmap.resolution=0.002", "heightmap.resolution", "points"});
  ExpectMentions(LoadError(env, {"heightmap.length=5"}),
                 {"--set heightmap.length=5", "heightmap.length", "terrain.border"});
  EXPECT_NO_THROW(LoadAppConfig(env, {"heightmap.length=5", "terrain.border=3"}));
  EXPECT_NO_THROW(LoadAppConfig(env, {"heightmap.length=5", "terrain.mode=plane"}));
  // Networks and rollouts that would not fit in memory.
  ExpectMentions(LoadError(env, {"policy.actor_hidden_dims=[512, 100000000]"}),
                 {"policy.actor_hidden_dims", "layer 1", "100000000"});
  ExpectMentions(LoadError(env, {"env.num_envs=1000000"}),
                 {"--set env.num_envs=1000000", "env.num_envs", "ppo.num_steps_per_env",
                  "transitions"});
}

TEST(ConfigErrors, RetiredKeysOfOlderConfigsAreAcceptedAndDoNothing) {
  // Every checkpoint written before their retirement holds sim.ls_iterations and robot.imu_site.
  const std::string old = WriteConfig(
      "retired.yaml", "defaults: [" + DefaultEnvConfigPath() + "]\nsim:\n  ls_iterations: 3\n"
      "robot:\n  imu_site: imu\n");
  EXPECT_EQ(Describe(LoadAppConfig(old, {}).env),
            Describe(LoadAppConfig(DefaultEnvConfigPath(), {}).env));
  // A misspelt key is still an error.
  ExpectMentions(LoadError(DefaultEnvConfigPath(), {"sim.ls_iteration=3"}),
                 {"sim.ls_iteration", "unknown key"});
}

TEST(ConfigErrors, ConstructorErrorsAreRethrownWithTheFile) {
  const std::string small = RepoPath("tests/data/env_small.yaml");
  const std::string lava = WriteConfig(
      "lava.yaml", "defaults: [" + small + "]\nterrain:\n  types: [flat, lava]\n");
  const AppConfig config = LoadAppConfig(lava, {});  // the reader does not know terrain names
  try {
    MakeVecEnv(config);
    ADD_FAILURE() << "no error for an unknown terrain type";
  } catch (const ConfigFileError& e) {
    ExpectMentions(e.what(), {"lava.yaml", "terrain.types", "'lava'"});
  }
  // The same path set on the command line names --set.
  const AppConfig set = LoadAppConfig(small, {"terrain.types=[lava]"});
  try {
    MakeVecEnv(set);
    ADD_FAILURE() << "no error for an unknown terrain type";
  } catch (const ConfigFileError& e) {
    ExpectMentions(e.what(), {"--set terrain.types=[lava]", "terrain.types", "lava"});
  }
  // Unknown reward term and heightmap source: file and path.
  const std::string reward = WriteConfig(
      "reward_name.yaml", "defaults: [" + small + "]\nrewards:\n  feet_slid: -0.1\n");
  try {
    MakeVecEnv(LoadAppConfig(reward, {}));
    ADD_FAILURE() << "no error for an unknown reward term";
  } catch (const ConfigFileError& e) {
    ExpectMentions(e.what(), {"reward_name.yaml", "rewards.feet_slid"});
  }
  try {
    MakeVecEnv(LoadAppConfig(small, {"heightmap.source=sonar"}));
    ADD_FAILURE() << "no error for an unknown heightmap source";
  } catch (const ConfigFileError& e) {
    ExpectMentions(e.what(), {"--set heightmap.source=sonar", "heightmap.source", "sonar"});
  }
  // RethrowWithFile itself: the file of the path's value, else of its nearest parent.
  try {
    RethrowWithFile(config.doc, ConfigError("terrain.types", "bad"));
  } catch (const ConfigFileError& e) {
    EXPECT_EQ(std::string(e.what()), lava + ": terrain.types: bad");
  }
  try {
    RethrowWithFile(config.doc, ConfigError("robot.joints[3].kp", "bad"));
  } catch (const ConfigFileError& e) {
    ExpectMentions(e.what(), {"g1.yaml", "robot.joints[3].kp: bad"});
  }
}

TEST(ConfigErrors, MissingFileSyntaxErrorAndCycle) {
  ExpectMentions(LoadError("/nonexistent/hmloco.yaml"),
                 {"/nonexistent/hmloco.yaml", "no such config file"});
  const std::string missing_parent =
      WriteConfig("missing_parent.yaml", "defaults: [no_such_parent.yaml]\n");
  ExpectMentions(LoadError(missing_parent), {"no_such_parent.yaml", "no such config file"});
  const std::string syntax = WriteConfig("syntax.yaml", "env:\n  num_envs: [2\nsim:\n  dt: 0.1\n");
  ExpectMentions(LoadError(syntax), {"syntax.yaml", "line"});
  const std::string top_list = WriteConfig("top_list.yaml", "- env\n- sim\n");
  ExpectMentions(LoadError(top_list), {"top_list.yaml", "mapping"});
  ExpectMentions(LoadError(RepoPath("tests/data/config_cycle_a.yaml")),
                 {"config_cycle_a.yaml", "cycle"});
  // A repeated key (yaml-cpp would keep the first silently), at the top and nested.
  const std::string twice = WriteConfig("twice.yaml", "env:\n  num_envs: 2\nenv:\n  seed: 3\n");
  ExpectMentions(LoadError(twice), {"twice.yaml", "key 'env' appears twice", "line 3"});
  const std::string nested =
      WriteConfig("nested.yaml", "ppo:\n  gamma: 0.9\n  lam: 0.9\n  gamma: 0.99\n");
  ExpectMentions(LoadError(nested), {"nested.yaml", "key 'ppo.gamma' appears twice", "line 4"});
  // An empty file is a valid, empty config.
  const std::string empty = WriteConfig("empty.yaml", "");
  EXPECT_EQ(LoadAppConfig(empty, {}).env.num_envs, EnvConfig().num_envs);
}

// Every field of an EnvConfig as text (the field tables' YAML), to compare two configs.
std::string Describe(const EnvConfig& c) {
  YAML::Emitter out;
  out << WriteEnvConfig(c);
  return out.c_str();
}

EnvConfig ReadDocument(const YamlDocument& doc) {
  EnvConfig config;
  ConfigReader root(doc, doc.root(), "");
  ReadEnvConfig(root, &config);
  root.Finish();
  return config;
}

TEST(ConfigDump, DumpRoundTripsToTheSameEnvConfig) {
  const std::vector<std::vector<std::string>> override_sets = {
      {},
      {"env.num_envs=3", "terrain.types=[rough, boxes]", "rewards.feet_slide=-0.25",
       "heightmap.noise={std: 0.02, dropout_prob: 0.1}", "heightmap.source=noisy",
       "observations.policy.history=3", "commands.heading_mode=true"},
  };
  for (const auto& overrides : override_sets) {
    const AppConfig loaded = LoadAppConfig(DefaultEnvConfigPath(), overrides);
    const std::string text = loaded.doc.Dump();
    const YamlDocument again = YamlDocument::FromString(text, "dump.yaml");
    EXPECT_EQ(Describe(ReadDocument(again)), Describe(loaded.env));
    EXPECT_EQ(again.Dump(), text);
    EXPECT_EQ(text.find("defaults"), std::string::npos);  // resolved: no includes left
  }
  // The overrides reached the structs (and so the dump).
  const AppConfig o = LoadAppConfig(DefaultEnvConfigPath(), override_sets[1]);
  EXPECT_EQ(o.env.num_envs, 3);
  EXPECT_EQ(o.env.heightmap.noise.dropout_prob, 0.1);
  EXPECT_EQ(o.env.heightmap.source, "noisy");
  EXPECT_EQ(o.env.policy_obs.history, 3);
  ExpectMentions(o.doc.Dump(), {"num_envs: 3", "dropout_prob: 0.1"});
  // The default config differs from the struct defaults where the YAML says so.
  const AppConfig d = LoadAppConfig(DefaultEnvConfigPath(), {});
  EXPECT_EQ(d.env.commands.vx_min, 0.0);
  EXPECT_EQ(d.env.robot.joints.size(), 23u);
  EXPECT_EQ(d.env.rewards.size(), 16u);
}

// The struct defaults and configs/env/default.yaml describe one default: every scalar section
// the YAML sets (sim, terrain, heightmap, commands, terminations, env) reads the same from an
// empty config, so code that builds an EnvConfig{} gets what the documented file says.
TEST(ConfigDefaults, StructDefaultsEqualTheDefaultYaml) {
  const std::string empty = WriteConfig("empty_defaults.yaml", "");
  std::istringstream from_yaml(Describe(LoadAppConfig(DefaultEnvConfigPath(), {}).env));
  std::istringstream from_struct(Describe(LoadAppConfig(empty, {}).env));
  std::map<std::string, std::string> yaml_lines, struct_lines;
  for (std::string line; std::getline(from_yaml, line);) yaml_lines[line.substr(0, line.find(' '))] = line;
  for (std::string line; std::getline(from_struct, line);) {
    struct_lines[line.substr(0, line.find(' '))] = line;
  }
  for (const char* section : {"env", "sim", "terrain", "heightmap", "commands", "terminations"}) {
    EXPECT_EQ(struct_lines[section], yaml_lines[section]) << section;
  }
}

}  // namespace
}  // namespace hmloco::app
