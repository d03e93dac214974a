// Builds the VecEnv of a config, naming the config file in construction errors. The place that
// registers perception's heightmap sources with the env's registry before the env is built.
#pragma once

#include <memory>

#include "app/config/app_config.h"
#include "envs/vec_env.h"

namespace hmloco::app {

// first_env_index: see VecEnv (a data-parallel rank's place in the job).
std::unique_ptr<VecEnv> MakeVecEnv(const AppConfig& config, int first_env_index = 0);
std::unique_ptr<VecEnv> MakeVecEnv(const AppConfig& config, const EnvConfig& env_config,
                                   int first_env_index = 0);

}  // namespace hmloco::app
