// The configuration of a command that runs a trained policy (eval, render): the checkpoint's own
// resolved config, or --config FILE, then the --set overrides.
#pragma once

#include <string>
#include <vector>

#include "app/config/app_config.h"

namespace hmloco::app {

AppConfig LoadCheckpointConfig(const std::string& checkpoint, const std::string& config_file,
                               const std::vector<std::string>& overrides);

}  // namespace hmloco::app
