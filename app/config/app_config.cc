#include "app/config/app_config.h"

#include "app/config/config_reader.h"
#include "app/config/env_config_loader.h"
#include "app/config/perception_config_loader.h"
#include "envs/scene.h"

namespace hmloco::app {

AppConfig ReadAppConfig(YamlDocument doc) {
  AppConfig config{std::move(doc), {}, {}, {}, {}, {}, {}, {}};
  ConfigReader root(config.doc, config.doc.root(), "");
  ReadEnvConfig(root, &config.env);
  ReadPolicyConfig(root.Child("policy"), &config.policy);
  ReadPpoConfig(root.Child("ppo"), &config.ppo);
  ReadRunnerConfig(root.Child("runner"), &config.runner);
  ReadSymmetryConfig(root.Child("symmetry"), &config.symmetry);
  ReadSensorsConfig(root.Child("sensors"), &config.sensors);
  ReadDatasetConfig(root.Child("dataset"), &config.dataset);
  root.Finish();
  // The rollout holds every env's observations for every step of an iteration.
  constexpr double kMaxTransitions = 4e6;  // ~ 10 GB at the default terrain observations
  const double transitions = double(config.env.num_envs) * config.ppo.num_steps_per_env;
  if (transitions > kMaxTransitions) {
    root.Fail("env.num_envs",
              "env.num_envs x ppo.num_steps_per_env = " + std::to_string(int64_t(transitions)) +
                  " transitions per iteration, more than the " +
                  std::to_string(int64_t(kMaxTransitions)) + " a rollout may hold in memory");
  }
  try {
    config.policy.Validate();
    config.ppo.Validate();
  } catch (const ConfigError& e) {
    RethrowWithFile(config.doc, e);
  }
  return config;
}

AppConfig LoadAppConfig(const std::string& path, const std::vector<std::string>& overrides) {
  YamlDocument doc = YamlDocument::Load(path);
  for (const std::string& o : overrides) doc.ApplyOverride(o);
  return ReadAppConfig(std::move(doc));
}

void RethrowWithFile(const YamlDocument& doc, const ConfigError& error) {
  throw ConfigFileError(doc.OriginOf(error.path()) + ": " + error.what());
}

std::string DefaultEnvConfigPath() { return ResolveRepoPath("configs/env/default.yaml"); }

}  // namespace hmloco::app
