// The depth camera as a frame sensor: one image, "depth" (sensors.depth.height x width), CLEAN:
// the dataset stores it so and the trainers and the EDS source add the stereo noise themselves.
#include <memory>

#include "envs/sensors/depth_camera.h"
#include "perception/sensors/frame_sensor.h"

namespace hmloco {
namespace {

class DepthFrameSensor : public FrameSensor {
 public:
  explicit DepthFrameSensor(const FrameSensorContext& c)
      : camera_(c.model, c.terrain, c.sensors->depth) {
    depth_.setZero(camera_.height(), camera_.width());
  }

  void Capture(const mjData* d, float* const* out) override {
    camera_.Render(d, &depth_);
    float* image = out[0];
    for (int r = 0; r < depth_.rows(); ++r) {
      for (int c = 0; c < depth_.cols(); ++c) image[r * depth_.cols() + c] = depth_(r, c);
    }
  }

 private:
  DepthCamera camera_;
  Eigen::MatrixXf depth_;  // (height x width) metres along the optical axis
};

}  // namespace

FrameSensorEntry DepthFrameSensorEntry() {
  return {[](const SensorsConfig& s) {
            return std::vector<ImageChannel>{
                {kDepthImage, s.depth.height, s.depth.width, PixelType::kFloat32}};
          },
          [](const FrameSensorContext& c) -> std::unique_ptr<FrameSensor> {
            return std::make_unique<DepthFrameSensor>(c);
          }};
}

}  // namespace hmloco
