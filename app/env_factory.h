// Builds the VecEnv of a config, naming the config file in construction errors. The place that
// registers perception's heightmap sources with the env's registry before the env is built.
#pragma once

#include <memory>

#include "app/config/app_config.h"
#include "envs/vec_env.h"

namespace hmloco::app {

std::unique_ptr<VecEnv> MakeVecEnv(const AppConfig& config);
std::unique_ptr<VecEnv> MakeVecEnv(const AppConfig& config, const EnvConfig& env_config);

}  // namespace hmloco::app
