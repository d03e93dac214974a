// YAML -> the perception sections: `sensors:` (SensorsConfig: depth, lidar, range_image,
// depth_noise, lidar_noise) and `dataset:` (DatasetConfig with its `walk:` child).
#pragma once

#include <string>

#include "app/config/config_reader.h"
#include "envs/sensors/sensor_config.h"
#include "perception/dataset/dataset_config.h"

namespace hmloco::app {

// Each reads its section (`reader` = root.Child("sensors") / root.Child("dataset"); absent keys
// keep the defaults), finishes it (unknown keys are errors) and validates the result: an invalid
// value throws ConfigFileError naming the file that set it, the path and the value.
void ReadSensorsConfig(ConfigReader reader, SensorsConfig* config);
void ReadDatasetConfig(ConfigReader reader, DatasetConfig* config);

// The sensors that recorded a dataset: its `sensors_config` attribute (the JSON that
// SensorsConfigToJson wrote; JSON is YAML) read through the same field table, so a missing key
// keeps its default (a file from before the key existed) and a bad one is an error naming
// `dataset_file`'s sensors_config and the key.
SensorsConfig ReadDatasetSensors(const std::string& sensors_json, const std::string& dataset_file);

}  // namespace hmloco::app
