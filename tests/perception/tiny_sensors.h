// Sensors small enough that a frame takes well under a millisecond: 16 x 12 depth, a 24 x 8 range
// image from 1500 LiDAR rays.
#pragma once

#include "envs/sensors/sensor_config.h"

namespace hmloco {

inline SensorsConfig TinySensors() {
  SensorsConfig s;
  s.depth.width = 16;
  s.depth.height = 12;
  s.lidar.points_per_frame = 1500;
  s.range_image.width = 24;
  s.range_image.height = 8;
  return s;
}

}  // namespace hmloco
