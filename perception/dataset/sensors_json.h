// The sensor configuration as JSON text, stored in the dataset file so a reader knows exactly
// which sensors (mounts, resolutions, ranges, filters, noise) produced the frames.
#pragma once

#include <string>

#include "envs/sensors/sensor_config.h"

namespace hmloco {

std::string SensorsConfigToJson(const SensorsConfig& config);

}  // namespace hmloco
