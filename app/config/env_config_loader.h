// YAML -> EnvConfig: the sections env, sim, robot, terrain, heightmap, commands, rewards,
// observations and terminations of a configuration document.
#pragma once

#include "app/config/config_reader.h"
#include "envs/env_config.h"

namespace hmloco::app {

// Reads the environment sections of `root` (the document's top-level reader) into *config,
// keeping defaults for absent keys, and finishes each section (unknown keys are errors).
void ReadEnvConfig(ConfigReader& root, EnvConfig* config);

// The environment sections as YAML with every field of the tables explicit (struct defaults
// included) and the rewards as configured: ReadEnvConfig of it gives `config` back.
YAML::Node WriteEnvConfig(EnvConfig config);

}  // namespace hmloco::app
