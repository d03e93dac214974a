#include "app/env_factory.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "perception/eds/source/eds_heightmap_source.h"

namespace hmloco::app {
namespace {

// heightmap.enabled: false is the blind variant of a config: the policy's heightmap term is
// dropped (the critic keeps heightmap_gt). Said once, so a config that meant to keep it sees why.
void SayWhenTheHeightmapIsDropped(const EnvConfig& env) {
  const auto& terms = env.policy_obs.terms;
  const bool has_term = std::any_of(terms.begin(), terms.end(),
                                    [](const auto& t) { return t.name == "heightmap"; });
  if (env.heightmap.enabled || !has_term) return;
  static bool said = false;
  if (said) return;
  said = true;
  spdlog::info("heightmap.enabled is false: the policy's 'heightmap' term is dropped (a blind "
               "policy)");
}

}  // namespace

std::unique_ptr<VecEnv> MakeVecEnv(const AppConfig& config, int first_env_index) {
  return MakeVecEnv(config, config.env, first_env_index);
}

std::unique_ptr<VecEnv> MakeVecEnv(const AppConfig& config, const EnvConfig& env_config,
                                   int first_env_index) {
  try {
    // perception's sources read sections outside `env:` (sensors, the frame rate), so they are
    // registered with this config's values before every env is built.
    eds::RegisterEdsHeightmapSource({config.sensors, config.dataset.frame_rate});
    SayWhenTheHeightmapIsDropped(env_config);
    return std::make_unique<VecEnv>(env_config, first_env_index);
  } catch (const ConfigError& e) {
    RethrowWithFile(config.doc, e);
  }
}

}  // namespace hmloco::app
