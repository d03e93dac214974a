#include "app/config/app_config.h"

#include "app/config/config_reader.h"
#include "app/config/env_config_loader.h"
#include "envs/scene.h"

namespace hmloco::app {

AppConfig LoadAppConfig(const std::string& path, const std::vector<std::string>& overrides) {
  AppConfig config{YamlDocument::Load(path), {}};
  for (const std::string& o : overrides) config.doc.ApplyOverride(o);
  ConfigReader root(config.doc, config.doc.root(), "");
  ReadEnvConfig(root, &config.env);
  root.Finish();
  return config;
}

void RethrowWithFile(const YamlDocument& doc, const ConfigError& error) {
  throw ConfigFileError(doc.OriginOf(error.path()) + ": " + error.what());
}

std::string DefaultEnvConfigPath() { return ResolveRepoPath("configs/env/default.yaml"); }

}  // namespace hmloco::app
