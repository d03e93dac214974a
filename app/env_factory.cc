#include "app/env_factory.h"

#include "perception/eds/source/eds_heightmap_source.h"

namespace hmloco::app {

std::unique_ptr<VecEnv> MakeVecEnv(const AppConfig& config) {
  return MakeVecEnv(config, config.env);
}

std::unique_ptr<VecEnv> MakeVecEnv(const AppConfig& config, const EnvConfig& env_config) {
  try {
    // perception's sources read sections outside `env:` (sensors, the frame rate), so they are
    // registered with this config's values before every env is built.
    eds::RegisterEdsHeightmapSource({config.sensors, config.dataset.frame_rate});
    return std::make_unique<VecEnv>(env_config);
  } catch (const ConfigError& e) {
    RethrowWithFile(config.doc, e);
  }
}

}  // namespace hmloco::app
