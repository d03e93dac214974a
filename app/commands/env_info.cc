// hmloco env-info: the resolved environment (dimensions, slices, grid, rewards, terrain), or
// with --fields / --yaml the config field by field (app/config/field_table.h).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands/command.h"
#include "app/config/app_config_fields.h"
#include "app/config/env_config_loader.h"
#include "app/env_factory.h"

namespace hmloco::app {
namespace {

nlohmann::json SlicesJson(const std::vector<ObservationSlice>& slices) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : slices) out.push_back({{"name", s.name}, {"offset", s.offset}, {"size", s.size}});
  return out;
}

nlohmann::json SpecJson(const VecEnv& env) {
  const EnvSpec& spec = env.spec();
  const HeightmapGrid& g = spec.heightmap_grid;
  nlohmann::json rewards = nlohmann::json::object();
  for (size_t i = 0; i < spec.reward_names.size(); ++i) {
    rewards[spec.reward_names[i]] = spec.reward_weights[i];
  }
  return {
      {"num_envs", spec.num_envs},
      {"action_dim", spec.action_dim},
      {"joint_names", spec.joint_names},
      {"policy_obs_dim", spec.policy_obs_dim},
      {"critic_obs_dim", spec.critic_obs_dim},
      {"observations",
       {{"policy", SlicesJson(spec.policy_slices)}, {"critic", SlicesJson(spec.critic_slices)}}},
      {"heightmap",
       {{"enabled", spec.heightmap_enabled},
        {"source", spec.heightmap_source},
        {"nx", g.nx},
        {"ny", g.ny},
        {"num_points", g.num_points()},
        {"resolution", g.resolution},
        {"length", g.length},
        {"width", g.width},
        {"offset_x", g.offset_x}}},
      {"reward_terms", rewards},
      {"timing",
       {{"physics_dt", spec.physics_dt},
        {"decimation", spec.decimation},
        {"step_dt", spec.step_dt},
        {"max_episode_steps", spec.max_episode_steps}}},
      {"terrain",
       {{"mode", spec.terrain.mode},
        {"num_levels", spec.terrain.num_levels},
        {"types", spec.terrain.types},
        {"tile_size", spec.terrain.tile_size},
        {"resolution", spec.terrain.resolution},
        {"hfield_rows", spec.terrain.hfield_rows},
        {"hfield_cols", spec.terrain.hfield_cols}}},
  };
}

void PrintText(const VecEnv& env) {
  const EnvSpec& spec = env.spec();
  std::cout << "envs:        " << spec.num_envs << " (" << env.threads() << " threads)\n";
  std::cout << "timing:      physics dt " << spec.physics_dt << " s x decimation "
            << spec.decimation << " = control " << 1.0 / spec.step_dt << " Hz, episode "
            << spec.max_episode_steps << " steps\n";
  std::cout << "action_dim:  " << spec.action_dim << "\n";
  for (int i = 0; i < spec.action_dim; ++i) {
    std::cout << "  [" << i << "] " << spec.joint_names[i] << "\n";
  }
  auto print_group = [](const char* name, int dim, const std::vector<ObservationSlice>& slices) {
    std::cout << name << " observation: " << dim << "\n";
    for (const auto& s : slices) {
      std::cout << "  " << s.name << ": offset " << s.offset << ", size " << s.size << "\n";
    }
  };
  print_group("policy", spec.policy_obs_dim, spec.policy_slices);
  print_group("critic", spec.critic_obs_dim, spec.critic_slices);
  const HeightmapGrid& g = spec.heightmap_grid;
  std::cout << "heightmap:   " << (spec.heightmap_enabled ? spec.heightmap_source : "disabled (blind policy)")
            << ", " << g.nx << " x " << g.ny << " = " << g.num_points() << " points, "
            << g.length << " x " << g.width << " m at " << g.resolution << " m, offset_x "
            << g.offset_x << " m\n";
  std::cout << "rewards:\n";
  for (size_t i = 0; i < spec.reward_names.size(); ++i) {
    std::cout << "  " << spec.reward_names[i] << ": " << spec.reward_weights[i] << "\n";
  }
  std::cout << "terrain:     " << spec.terrain.mode;
  if (spec.terrain.mode != "plane") {
    std::cout << ", " << spec.terrain.num_levels << " levels x " << spec.terrain.types.size()
              << " types of " << spec.terrain.tile_size << " m tiles, heightfield "
              << spec.terrain.hfield_rows << " x " << spec.terrain.hfield_cols << " at "
              << spec.terrain.resolution << " m\n  columns:";
    for (const auto& t : spec.terrain.types) std::cout << " " << t;
  }
  std::cout << "\n";
}

// Every field of the config's tables (env, learning, sensors, dataset): key, resolved value, the
// struct default where the value differs, the allowed values and the meaning.
void PrintFields(AppConfig resolved) {
  AppConfig defaults{resolved.doc, {}, {}, {}, {}, {}, {}, {}};
  std::vector<FieldRow> rows, default_rows;
  ListFields list_resolved(&rows), list_defaults(&default_rows);
  Fields(list_resolved, resolved);
  Fields(list_defaults, defaults);
  size_t width = 0;
  for (const FieldRow& r : rows) width = std::max(width, r.key.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const FieldRow& r = rows[i];
    std::string value = r.value;
    if (r.value != default_rows[i].value) value += "  (default " + default_rows[i].value + ")";
    std::cout << std::left << std::setw(static_cast<int>(width) + 2) << r.key << value;
    if (!r.constraint.empty()) std::cout << "  " << r.constraint;
    if (!r.meaning.empty()) std::cout << "  # " << r.meaning;
    std::cout << "\n";
  }
  std::cout << "rewards: a map of registry terms with their own parameters (hmloco env-info)\n";
}

// The env config as YAML with every field explicit (rewards as the config gives them).
void PrintYaml(const EnvConfig& config) {
  YAML::Emitter out;
  out << WriteEnvConfig(config);
  std::cout << out.c_str() << std::endl;
}

}  // namespace

void AddEnvInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("env-info", "print the resolved environment");
  auto options = std::make_shared<ConfigOptions>();
  auto json = std::make_shared<bool>(false);
  AddConfigOptions(cmd, options.get(), DefaultEnvConfigPath());
  auto fields = std::make_shared<bool>(false);
  auto yaml = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->add_flag("--fields", *fields,
                "list every config key: value, default, allowed values, meaning");
  cmd->add_flag("--yaml", *yaml, "print the env config with every field explicit");
  cmd->callback([options, json, fields, yaml]() {
    const AppConfig config = options->Load();
    if (*fields) return PrintFields(config);
    if (*yaml) return PrintYaml(config.env);
    const auto env = MakeVecEnv(config);
    if (*json) {
      std::cout << SpecJson(*env).dump(2) << std::endl;
    } else {
      PrintText(*env);
    }
  });
}

}  // namespace hmloco::app
