// YAML -> the EDS training settings (configs/perception/eds_train.yaml): `autoencoder:` (stage 1,
// AutoencoderTrainConfig, with the per-modality encoder architecture) and `eds:` (stage 2,
// EdsTrainConfig with `loss:` and `model:` children). perception/eds/training/training_config.h
// has every field and its meaning.
#pragma once

#include <string>
#include <vector>

#include "app/config/config_reader.h"
#include "app/config/yaml_document.h"
#include "perception/eds/training/training_config.h"

namespace hmloco::app {

struct EdsTrainSettings {
  YamlDocument doc;
  eds::AutoencoderTrainConfig autoencoder;
  eds::EdsTrainConfig eds;
};

// Each reads its section (absent keys keep the defaults), finishes it (unknown keys are errors)
// and validates it: a bad value throws ConfigFileError naming the file that set it, the path and
// the value.
void ReadAutoencoderTrainConfig(ConfigReader reader, eds::AutoencoderTrainConfig* config);
void ReadEdsTrainConfig(ConfigReader reader, eds::EdsTrainConfig* config);

// Loads `path` (with its defaults and the --set overrides) and reads both sections; any other
// top-level key is an error.
EdsTrainSettings LoadEdsTrainSettings(const std::string& path,
                                      const std::vector<std::string>& overrides);

// configs/perception/eds_train.yaml
std::string DefaultEdsTrainConfigPath();

}  // namespace hmloco::app
