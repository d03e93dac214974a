#include "app/env_factory.h"

namespace hmloco::app {

std::unique_ptr<VecEnv> MakeVecEnv(const AppConfig& config) {
  return MakeVecEnv(config, config.env);
}

std::unique_ptr<VecEnv> MakeVecEnv(const AppConfig& config, const EnvConfig& env_config) {
  try {
    return std::make_unique<VecEnv>(env_config);
  } catch (const ConfigError& e) {
    RethrowWithFile(config.doc, e);
  }
}

}  // namespace hmloco::app
