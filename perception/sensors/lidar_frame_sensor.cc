// The LiDAR as a frame sensor: each frame continues the non-repetitive scan pattern, applies the
// range noise and dropped returns (part of the sensor), and projects the returns into the
// filtered range image "range" and its mask "range_mask" (sensors.range_image.height x width).
#include <memory>

#include "envs/random.h"
#include "envs/sensors/lidar.h"
#include "perception/lidar_projection.h"
#include "perception/sensor_noise.h"
#include "perception/sensors/frame_sensor.h"

namespace hmloco {
namespace {

class LidarFrameSensor : public FrameSensor {
 public:
  explicit LidarFrameSensor(const FrameSensorContext& c)
      : lidar_(c.model, c.terrain,
               [&] {
                 LidarConfig l = c.sensors->lidar;
                 l.seed = c.sensors->lidar.seed + static_cast<unsigned>(c.seed);
                 return l;
               }()),
        noise_((ValidateLidarNoiseConfig(c.sensors->lidar_noise), c.sensors->lidar_noise)),
        projector_(c.sensors->range_image),
        rng_(c.seed),
        located_range_(LidarLocatedRange(*c.sensors)) {
    points_.setZero(3, lidar_.points_per_frame());
  }

  void Capture(const mjData* d, float* const* out) override {
    const int count = lidar_.Scan(d, frame_++, &points_, located_range_);
    const int kept = noise_.Apply(rng_, &points_, count);
    projector_.Project(points_, kept, lidar_.projection_from_sensor());
    const int rows = projector_.height(), cols = projector_.width();
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        out[0][r * cols + c] = projector_.range()(r, c);
        out[1][r * cols + c] = projector_.mask()(r, c);
      }
    }
  }

 private:
  Lidar lidar_;
  LidarNoiseModel noise_;
  RangeImageProjector projector_;
  Rng rng_;
  double located_range_;     // m: Lidar::Scan's located_range
  int64_t frame_ = 0;        // continues the scan pattern across episodes
  Eigen::Matrix3Xf points_;  // (3 x points_per_frame) sensor frame
};

}  // namespace

FrameSensorEntry LidarFrameSensorEntry() {
  return {[](const SensorsConfig& s) {
            const int rows = s.range_image.height, cols = s.range_image.width;
            return std::vector<ImageChannel>{{kRangeImage, rows, cols, PixelType::kFloat32},
                                             {kRangeMaskImage, rows, cols, PixelType::kUint8}};
          },
          [](const FrameSensorContext& c) -> std::unique_ptr<FrameSensor> {
            return std::make_unique<LidarFrameSensor>(c);
          }};
}

}  // namespace hmloco
