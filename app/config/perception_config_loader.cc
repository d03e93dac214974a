#include "app/config/perception_config_loader.h"

#include "app/config/perception_config_fields.h"

namespace hmloco::app {

void ReadSensorsConfig(ConfigReader s, SensorsConfig* config) {
  ReadFields fields(s);
  Fields(fields, *config);
  s.Finish();
  Validated(s, [&] {
    ValidateDepthCameraConfig(config->depth);
    ValidateLidarConfig(config->lidar);
    ValidateRangeImageConfig(config->range_image);
    ValidateDepthNoiseConfig(config->depth_noise);
    ValidateLidarNoiseConfig(config->lidar_noise);
  });
}

void ReadDatasetConfig(ConfigReader r, DatasetConfig* config) {
  ReadFields fields(r);
  Fields(fields, *config);
  r.Finish();
  Validated(r, [&] { ValidateDatasetConfig(*config); });
}

SensorsConfig ReadDatasetSensors(const std::string& sensors_json, const std::string& dataset_file) {
  const YamlDocument doc =
      YamlDocument::FromString(sensors_json, dataset_file + " (attribute sensors_config)");
  SensorsConfig sensors;
  ReadSensorsConfig(ConfigReader(doc, doc.root(), "sensors"), &sensors);
  return sensors;
}

}  // namespace hmloco::app
