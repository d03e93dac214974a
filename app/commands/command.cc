#include "app/commands/command.h"

#include "envs/scene.h"

namespace hmloco::app {

std::string ResolveTrainConfigPath() { return ResolveRepoPath("configs/train/flat.yaml"); }

AppConfig ConfigOptions::Load() const { return LoadAppConfig(config, overrides); }

void AddConfigOptions(CLI::App* command, ConfigOptions* options, const std::string& default_path) {
  options->config = default_path;
  command->add_option("--config", options->config, "YAML config file")
      ->capture_default_str();
  command->add_option("--set", options->overrides,
                      "override a config value: dotted.key=value (repeatable)")
      ->take_all();
}

}  // namespace hmloco::app
