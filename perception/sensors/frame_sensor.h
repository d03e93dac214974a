// A simulated sensor of the perception pipeline: every frame it writes one or more images
// (image_channel.h) from an env's kinematics. FrameCapture (perception/dataset/frame_capture.h)
// builds every registered sensor per env and stores their images by name, so the dataset file,
// its reader and the EDS heightmap source carry a new sensor's images without naming it.
//
// Adding a sensor is one file plus one registration line: a .cc defining a FrameSensor and its
// two entry functions (the images a config produces, and the factory), and its entry in
// FrameSensorRegistry (frame_sensor_registry.cc), or RegisterFrameSensor before the first
// capture is built. Feeding its images to the EDS is a modality (perception/eds/modality_images.h).
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "envs/sensors/sensor_config.h"
#include "envs/sensors/terrain_grid.h"
#include "perception/dataset/image_channel.h"

namespace hmloco {

class FrameSensor {
 public:
  virtual ~FrameSensor() = default;
  // Writes one frame from d's kinematics (poses up to date): out[i] receives the i-th image of
  // the sensor's FrameSensorEntry::images, row-major (rows x cols). Sensors of distinct envs may
  // capture on distinct threads; nothing is allocated after the first call.
  virtual void Capture(const mjData* d, float* const* out) = 0;
};

// What a sensor is built from.
struct FrameSensorContext {
  const mjModel* model = nullptr;
  std::shared_ptr<const TerrainGrid> terrain;  // the ray-marching grid of the model's terrain
  const SensorsConfig* sensors = nullptr;      // validated by the sensor that reads a field
  uint64_t seed = 0;                           // this env's: noise and scan phase
};

struct FrameSensorEntry {
  // The images the sensor writes under this config, in the order of Capture's out.
  std::function<std::vector<ImageChannel>(const SensorsConfig&)> images;
  // Validates its part of the config (ConfigError "sensors.*") and builds the sensor.
  std::function<std::unique_ptr<FrameSensor>(const FrameSensorContext&)> make;
};

// Sensors by name, built in name order; the built-in "depth" and "lidar" are inserted on first
// use (a static registrar in a static library may be dropped by the linker).
std::map<std::string, FrameSensorEntry>& FrameSensorRegistry();
void RegisterFrameSensor(const std::string& name, FrameSensorEntry entry);

// Every registered sensor's images under `sensors`, in build order.
std::vector<ImageChannel> FrameSensorImages(const SensorsConfig& sensors);

}  // namespace hmloco
