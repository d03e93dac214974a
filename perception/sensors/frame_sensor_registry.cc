#include "perception/sensors/frame_sensor.h"

#include <utility>

namespace hmloco {

// Defined in each sensor's own file.
FrameSensorEntry DepthFrameSensorEntry();  // depth_frame_sensor.cc
FrameSensorEntry LidarFrameSensorEntry();  // lidar_frame_sensor.cc

std::map<std::string, FrameSensorEntry>& FrameSensorRegistry() {
  static std::map<std::string, FrameSensorEntry> registry = {
      {"depth", DepthFrameSensorEntry()},
      {"lidar", LidarFrameSensorEntry()},
  };
  return registry;
}

void RegisterFrameSensor(const std::string& name, FrameSensorEntry entry) {
  FrameSensorRegistry()[name] = std::move(entry);
}

std::vector<ImageChannel> FrameSensorImages(const SensorsConfig& sensors) {
  std::vector<ImageChannel> images;
  for (const auto& [name, entry] : FrameSensorRegistry()) {
    for (ImageChannel& c : entry.images(sensors)) images.push_back(std::move(c));
  }
  return images;
}

}  // namespace hmloco
