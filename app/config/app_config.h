// The whole configuration of a hmloco run: the document (for errors and the run directory) and
// the typed structs of every section. Only app/ reads YAML.
#pragma once

#include <string>
#include <vector>

#include "app/config/rl_config_loader.h"
#include "app/config/yaml_document.h"
#include "envs/env_config.h"
#include "envs/sensors/sensor_config.h"
#include "perception/dataset/dataset_config.h"
#include "policy/actor_critic.h"
#include "rl/ppo.h"

namespace hmloco::app {

struct AppConfig {
  YamlDocument doc;
  EnvConfig env;
  ActorCriticConfig policy;
  rl::PpoConfig ppo;
  RunnerConfig runner;
  rl::SymmetryConfig symmetry;
  SensorsConfig sensors;
  DatasetConfig dataset;
};

// Reads every section of an already loaded (and overridden) document.
AppConfig ReadAppConfig(YamlDocument doc);

// Loads `path` (with its defaults and the --set overrides) and reads every section; unknown
// keys, wrong types and out-of-range values throw ConfigFileError naming file, path and value.
AppConfig LoadAppConfig(const std::string& path, const std::vector<std::string>& overrides);

// Re-throws a ConfigError from a constructor (which knows only the config path) as a
// ConfigFileError naming the file that set that path.
[[noreturn]] void RethrowWithFile(const YamlDocument& doc, const ConfigError& error);

// The default config of the env-related subcommands.
std::string DefaultEnvConfigPath();

}  // namespace hmloco::app
