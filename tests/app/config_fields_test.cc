// The env config's field tables (app/config/env_config_fields.h): the documented defaults in
// configs/env/default.yaml equal the struct defaults field by field, the table's YAML reads back
// to the same config, every field it lists is read, and the constraints it lists are enforced.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "app/config/app_config.h"
#include "app/config/app_config_fields.h"
#include "app/config/eds_train_config_loader.h"
#include "app/config/env_config_loader.h"
#include "app/config/perception_config_loader.h"
#include "perception/dataset/sensors_json.h"
#include "tests/test_support.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

// Every field of a config struct as its table lists it (EnvConfig, AppConfig, SensorsConfig, ...).
template <typename Config>
std::vector<FieldRow> Rows(Config c) {
  std::vector<FieldRow> rows;
  ListFields list(&rows);
  Fields(list, c);
  return rows;
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("hmloco_config_fields_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

std::string YamlText(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

// The test that the struct comments promise: a default written in two places that disagree
// (commands.vx_min was -1.0 in the struct and 0.0 in the YAML) fails here, naming the key.
TEST(EnvConfigFields, DefaultYamlEqualsTheStructDefaultsFieldByField) {
  const std::vector<FieldRow> yaml = Rows(LoadAppConfig(DefaultEnvConfigPath(), {}).env);
  const std::vector<FieldRow> structs = Rows(EnvConfig());
  ASSERT_EQ(yaml.size(), structs.size());
  int compared = 0;
  for (size_t i = 0; i < yaml.size(); ++i) {
    ASSERT_EQ(yaml[i].key, structs[i].key);
    if (yaml[i].type == "list") continue;  // joints, terms: data with no struct default
    EXPECT_EQ(yaml[i].value, structs[i].value)
        << yaml[i].key << ": configs/env/default.yaml has " << yaml[i].value
        << ", envs/env_config.h " << structs[i].value;
    ++compared;
  }
  EXPECT_GT(compared, 70);
}

TEST(EnvConfigFields, WrittenYamlReadsBackToTheSameConfig) {
  for (const std::string config : {"configs/env/default.yaml", "configs/train/terrain_stage2.yaml"}) {
    const EnvConfig loaded = LoadAppConfig(hmloco::testing::RepoPath(config), {}).env;
    const std::string text = YamlText(WriteEnvConfig(loaded));
    const EnvConfig again =
        LoadAppConfig(WriteFile("written.yaml", text), {}).env;  // only the written fields
    const std::vector<FieldRow> a = Rows(loaded), b = Rows(again);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].value, b[i].value) << config << ": " << a[i].key;
    EXPECT_EQ(YamlText(WriteEnvConfig(again)), text) << config;  // joints, terms, rewards too
  }
}

// Every shipped training recipe loads (a key that a refactor renamed breaks the recipe, not
// only the run that next uses it), and the arms of one study differ only in their lever.
TEST(AppConfigFiles, EveryShippedTrainConfigLoads) {
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(hmloco::testing::RepoPath("configs/train"))) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadAppConfig(entry.path().string(), {})) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 29);
}

// The keys whose values differ between two resolved configs: the field tables' scalars, and
// the lists the tables do not spell out (one key per reward term, each observation group whole)
// from the written env config.
std::vector<std::string> DifferingKeys(const AppConfig& a, const AppConfig& b) {
  const std::vector<FieldRow> ra = Rows(a), rb = Rows(b);
  EXPECT_EQ(ra.size(), rb.size());
  std::vector<std::string> keys;
  for (size_t i = 0; i < std::min(ra.size(), rb.size()); ++i) {
    if (ra[i].value != rb[i].value) keys.push_back(ra[i].key);
  }
  const YAML::Node ya = WriteEnvConfig(a.env), yb = WriteEnvConfig(b.env);
  std::map<std::string, std::string> rewards_a, rewards_b;
  for (const auto& r : ya["rewards"]) rewards_a[r.first.as<std::string>()] = YamlText(r.second);
  for (const auto& r : yb["rewards"]) rewards_b[r.first.as<std::string>()] = YamlText(r.second);
  for (const auto& [name, text] : rewards_a) {
    if (!rewards_b.count(name) || rewards_b[name] != text) keys.push_back("rewards." + name);
  }
  for (const auto& [name, text] : rewards_b) {
    if (!rewards_a.count(name)) keys.push_back("rewards." + name);
  }
  for (const char* group : {"policy", "critic"}) {
    if (YamlText(ya["observations"][group]) != YamlText(yb["observations"][group])) {
      keys.push_back(std::string("observations.") + group);
    }
  }
  return keys;
}

// A study's arm against its equal-step control: only the lever (keys under one of `levers`) and
// the run's name may differ, so the comparison in docs/benchmarks.md measures the lever alone;
// and both spend the same env steps (a batch lever changes the iterations to keep them).
TEST(AppConfigFiles, StudyArmsDifferFromTheirControlOnlyInTheirLever) {
  struct Arm {
    std::string control, arm;
    std::vector<std::string> levers;  // key prefixes
  };
  const std::vector<Arm> arms = {
      {"terrain_stage12_control", "terrain_stage14_batch",
       {"env.num_envs", "ppo.max_iterations", "runner.save_interval"}},
      {"terrain_stage12_control", "terrain_stage17_actor_history", {"observations.policy"}},
      {"terrain_stage12_control", "terrain_stage16_privileged_critic", {"observations.critic"}},
      {"terrain_stage12_control", "terrain_stage15_swing_height", {"rewards.feet_swing_height"}},
      {"terrain_stage12_control", "terrain_stage14_small_steps", {"ppo.desired_kl", "ppo.min_lr"}},
      {"terrain_stage12_control", "terrain_stage13_descent_share", {"terrain.type_shares"}},
      {"terrain_stage12_control", "terrain_stage12_symmetry", {"symmetry."}},
      {"terrain_stage12_control", "terrain_stage12_mirror_loss", {"symmetry."}},
      {"terrain_stage8", "terrain_stage8_edge", {"rewards.feet_edge"}},
      {"terrain_stage8", "terrain_stage8_demote", {"terrain.demote_fraction"}},
      {"terrain_stage8", "terrain_stage9_wide", {"policy.actor_hidden_dims", "policy.critic_hidden_dims"}},
      {"terrain_stage7", "terrain_stage7_stumble", {"rewards.feet_stumble"}},
      {"terrain_stage6", "terrain_stage6_lookahead", {"rewards.feet_swing_height"}},
  };
  const auto load = [](const std::string& name) {
    return LoadAppConfig(hmloco::testing::RepoPath("configs/train/" + name + ".yaml"), {});
  };
  const auto env_steps = [](const AppConfig& c) {
    return static_cast<int64_t>(c.env.num_envs) * c.ppo.num_steps_per_env * c.ppo.max_iterations;
  };
  for (const Arm& a : arms) {
    const AppConfig control = load(a.control), arm = load(a.arm);
    EXPECT_EQ(env_steps(arm), env_steps(control)) << a.arm << " against " << a.control;
    const std::vector<std::string> keys = DifferingKeys(control, arm);
    bool lever_differs = false;
    for (const std::string& key : keys) {
      bool is_lever = false;
      for (const std::string& prefix : a.levers) is_lever |= key.rfind(prefix, 0) == 0;
      lever_differs |= is_lever;
      EXPECT_TRUE(is_lever || key == "runner.name") << a.arm << " against " << a.control << ": " << key;
    }
    EXPECT_TRUE(lever_differs) << a.arm << ": its lever is the same as " << a.control << "'s";
  }
}

// A ranged field of the table: its bounds parsed back from the constraint text "[min, max]".
bool RangeOf(const FieldRow& row, double* lo, double* hi) {
  if (row.constraint.empty() || row.constraint[0] != '[') return false;
  *lo = std::stod(row.constraint.substr(1));
  *hi = std::stod(row.constraint.substr(row.constraint.find(',') + 1));
  return true;
}

// The node of dotted `key` under root.
YAML::Node At(YAML::Node root, const std::string& key) {
  YAML::Node node = root;
  size_t start = 0;
  for (size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
    node.reset(node[key.substr(start, dot - start)]);
  }
  return node;
}

// Moves every ranged number of `rows` a little inside its range, in `node` (the YAML the rows
// were listed from); returns how many.
int MoveRangedNumbers(const std::vector<FieldRow>& rows, YAML::Node node) {
  int moved = 0;
  for (const FieldRow& row : rows) {
    double lo = 0, hi = 0;
    if (!RangeOf(row, &lo, &hi)) continue;
    const std::string leaf = row.key.substr(row.key.rfind('.') + 1);
    YAML::Node parent = At(node, row.key);
    const double v = std::stod(row.value);
    if (row.type == "int") {
      parent[leaf] = static_cast<int>(v < hi ? v + 1 : v - 1);
    } else {
      const double step = std::min(1e-3 * (hi - lo), 0.01 * std::max(std::abs(v), 0.01));
      parent[leaf] = v + step <= hi ? v + step : v - step;
    }
    ++moved;
  }
  return moved;
}

// A field listed by the table but not read would keep its default: move every ranged number,
// write, read back, and expect every one of them changed (env and learning sections).
TEST(EnvConfigFields, EveryListedNumberIsReadFromYaml) {
  AppConfig config = LoadAppConfig(DefaultEnvConfigPath(), {});
  const std::vector<FieldRow> rows = Rows(config);
  YAML::Node node(YAML::NodeType::Map);
  WriteFields writer(node);
  Fields(writer, config);
  node["rewards"] = WriteEnvConfig(config.env)["rewards"];
  EXPECT_GT(MoveRangedNumbers(rows, node), 70);
  const std::vector<FieldRow> read =
      Rows(LoadAppConfig(WriteFile("changed.yaml", YamlText(node)), {}));
  ASSERT_EQ(read.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    double lo = 0, hi = 0;
    if (RangeOf(rows[i], &lo, &hi)) {
      EXPECT_NE(read[i].value, rows[i].value) << rows[i].key << " was not read";
    }
  }
}

// The same for the EDS training settings (their own document, configs/perception/eds_train.yaml).
TEST(EnvConfigFields, EveryListedEdsTrainingNumberIsReadFromYaml) {
  EdsTrainSettings settings = LoadEdsTrainSettings(DefaultEdsTrainConfigPath(), {});
  std::vector<FieldRow> rows;
  ListFields list(&rows);
  Fields(list, settings);
  YAML::Node node(YAML::NodeType::Map);
  WriteFields writer(node);
  Fields(writer, settings);
  EXPECT_GT(MoveRangedNumbers(rows, node), 25);
  EdsTrainSettings again = LoadEdsTrainSettings(WriteFile("eds_train.yaml", YamlText(node)), {});
  std::vector<FieldRow> read;
  ListFields list_again(&read);
  Fields(list_again, again);
  ASSERT_EQ(read.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    double lo = 0, hi = 0;
    if (RangeOf(rows[i], &lo, &hi)) {
      EXPECT_NE(read[i].value, rows[i].value) << rows[i].key << " was not read";
    }
  }
}

TEST(EnvConfigFields, ListedConstraintsAreEnforcedNamingTheKey) {
  for (const FieldRow& row : Rows(LoadAppConfig(DefaultEnvConfigPath(), {}))) {
    double lo = 0, hi = 0;
    if (!RangeOf(row, &lo, &hi) || hi > 1e8) continue;
    const std::string set = row.key + "=" + std::to_string(hi * 2 + 1);
    try {
      LoadAppConfig(DefaultEnvConfigPath(), {set});
      ADD_FAILURE() << "--set " << set << " was accepted";
    } catch (const ConfigFileError& e) {
      EXPECT_NE(std::string(e.what()).find(row.key), std::string::npos) << e.what();
    }
  }
}

// A dataset's sensors_config (the JSON its recorder wrote) reads back through the sensors' field
// table to the config that recorded it, and a bad value names the dataset and the key.
TEST(EnvConfigFields, DatasetSensorsJsonReadsBackToTheRecordingConfig) {
  SensorsConfig sensors;
  sensors.depth.max_range = 4.5;
  sensors.depth.mount.name = "head_camera";
  sensors.lidar.points_per_frame = 1234;
  sensors.range_image.width = 100;
  sensors.depth_noise.stereo = false;
  sensors.depth_noise.closed_loop = true;
  sensors.lidar_noise.range_std = 0.03;
  const std::vector<FieldRow> written = Rows(sensors);
  const std::vector<FieldRow> read =
      Rows(ReadDatasetSensors(SensorsConfigToJson(sensors), "d.h5"));
  ASSERT_EQ(read.size(), written.size());
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].key, written[i].key);
    EXPECT_EQ(read[i].value, written[i].value) << written[i].key;
  }
  sensors.depth.width = -3;
  try {
    ReadDatasetSensors(SensorsConfigToJson(sensors), "d.h5");
    FAIL() << "expected an error";
  } catch (const ConfigFileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("d.h5"), std::string::npos) << what;
    EXPECT_NE(what.find("sensors.depth.width"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace hmloco::app
