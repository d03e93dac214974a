// The frame-sensor interface (perception/sensors/frame_sensor.h): the built-in sensors' images
// (names, sizes, pixel types) follow the config; FrameCapture's depth and LiDAR images are exactly
// what the camera, and the LiDAR through its noise model and range-image projection, produce on
// their own; and a sensor registered by this test alone reaches the episode buffer, the dataset
// file and the reader by its name, with nothing else changed.
#include "perception/sensors/frame_sensor.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "envs/random.h"
#include "envs/sensors/depth_camera.h"
#include "envs/sensors/lidar.h"
#include "envs/vec_env.h"
#include "perception/dataset/dataset_reader.h"
#include "perception/dataset/dataset_writer.h"
#include "perception/dataset/frame_capture.h"
#include "perception/lidar_projection.h"
#include "perception/sensor_noise.h"
#include "tests/envs/env_test_config.h"
#include "tests/perception/tiny_sensors.h"

namespace hmloco {
namespace {

EnvConfig TinyEnvConfig() {
  EnvConfig c = testing::SmallEnvConfig();
  c.num_envs = 1;
  c.heightmap.length = 0.28;
  c.heightmap.width = 0.14;
  return c;
}

BaseKinematics BaseOf(const RobotState& s) {
  return {s.base_pos_w, s.base_quat_w, s.base_lin_vel_b, s.base_ang_vel_b};
}

std::shared_ptr<const TerrainGrid> GridOf(const VecEnv& env) {
  return std::make_shared<const TerrainGrid>(env.model(),
                                             mj_name2id(env.model(), mjOBJ_GEOM, "terrain"));
}

TEST(FrameSensors, BuiltInImagesFollowTheConfig) {
  const SensorsConfig s = TinySensors();
  const std::vector<ImageChannel> expected = {{kDepthImage, 12, 16, PixelType::kFloat32},
                                              {kRangeImage, 8, 24, PixelType::kFloat32},
                                              {kRangeMaskImage, 8, 24, PixelType::kUint8}};
  EXPECT_EQ(FrameSensorImages(s), expected);
  const DatasetLayout l = MakeDatasetLayout(s, TinyEnvConfig().heightmap);
  EXPECT_EQ(l.images, expected);
  EXPECT_EQ(l.ImageIndex(kRangeMaskImage), 2);
  EXPECT_EQ(l.ImageIndex("thermal"), -1);
  try {
    l.Image("thermal");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("thermal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("range_mask"), std::string::npos) << e.what();
  }
}

TEST(FrameSensors, CaptureWritesWhatTheCameraAndTheLidarProduceOnTheirOwn) {
  VecEnv env(TinyEnvConfig());
  env.Reset();
  const SensorsConfig sensors = TinySensors();
  const uint64_t seed = 5;
  FrameCapture capture(env.model(), GridOf(env), sensors, env.terrain(), env.config().heightmap,
                       seed);
  EpisodeBuffer buffer;
  buffer.Allocate(capture.layout(), 3);

  DepthCamera camera(env.model(), GridOf(env), sensors.depth);
  LidarConfig lidar_config = sensors.lidar;
  lidar_config.seed = sensors.lidar.seed + static_cast<unsigned>(seed);
  Lidar lidar(env.model(), GridOf(env), lidar_config);
  LidarNoiseModel noise(sensors.lidar_noise);
  RangeImageProjector projector(sensors.range_image);
  Rng rng(seed);
  Eigen::MatrixXf depth;
  Eigen::Matrix3Xf points;
  for (int k = 0; k < 3; ++k) {
    if (k > 0) env.Step(Eigen::MatrixXf::Zero(env.action_dim(), 1));
    capture.Capture(env.data(0), BaseOf(env.state(0)), &buffer);
    camera.Render(env.data(0), &depth);
    const int count = lidar.Scan(env.data(0), k, &points, LidarLocatedRange(sensors));
    projector.Project(points, noise.Apply(rng, &points, count), lidar.projection_from_sensor());
    const float* d = buffer.image_frame(0, k);
    for (int r = 0; r < depth.rows(); ++r) {
      for (int c = 0; c < depth.cols(); ++c) ASSERT_EQ(d[r * depth.cols() + c], depth(r, c));
    }
    const float* range = buffer.image_frame(1, k);
    const float* mask = buffer.image_frame(2, k);
    int measured = 0;
    for (int r = 0; r < projector.height(); ++r) {
      for (int c = 0; c < projector.width(); ++c) {
        ASSERT_EQ(range[r * projector.width() + c], projector.range()(r, c)) << k;
        ASSERT_EQ(mask[r * projector.width() + c], projector.mask()(r, c)) << k;
        measured += projector.mask()(r, c);
      }
    }
    EXPECT_GT(measured, 20) << k;  // the images are not trivially empty
  }
  EXPECT_EQ(buffer.frames, 3);
}

// A sensor that exists only in this test: a 2 x 3 image of the base height plus the pixel index.
class BaseHeightSensor : public FrameSensor {
 public:
  void Capture(const mjData* d, float* const* out) override {
    for (int i = 0; i < 6; ++i) out[0][i] = static_cast<float>(d->qpos[2]) + i;
  }
};

TEST(FrameSensors, ARegisteredSensorReachesTheBufferTheFileAndTheReaderByName) {
  RegisterFrameSensor("zz_base_height",
                      {[](const SensorsConfig&) {
                         return std::vector<ImageChannel>{
                             {"base_height", 2, 3, PixelType::kFloat32}};
                       },
                       [](const FrameSensorContext&) -> std::unique_ptr<FrameSensor> {
                         return std::make_unique<BaseHeightSensor>();
                       }});
  VecEnv env(TinyEnvConfig());
  env.Reset();
  const SensorsConfig sensors = TinySensors();
  FrameCapture capture(env.model(), GridOf(env), sensors, env.terrain(), env.config().heightmap,
                       1);
  ASSERT_EQ(capture.layout().images.size(), 4u);
  EXPECT_EQ(capture.layout().images.back(),
            (ImageChannel{"base_height", 2, 3, PixelType::kFloat32}));
  EpisodeBuffer buffer;
  buffer.Allocate(capture.layout(), 4);
  std::vector<double> heights;
  for (int k = 0; k < 4; ++k) {
    if (k > 0) env.Step(Eigen::MatrixXf::Zero(env.action_dim(), 1));
    heights.push_back(env.data(0)->qpos[2]);
    capture.Capture(env.data(0), BaseOf(env.state(0)), &buffer);
  }

  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hmloco_frame_sensor_test_" + std::to_string(getpid()) + ".h5"))
                               .string();
  {
    DatasetMetadata meta;
    meta.layout = capture.layout();
    meta.sequence_length = 4;
    meta.terrain_types = {"flat"};
    meta.sensors_config = "{}";
    DatasetWriter writer(path, meta, {1, 2});
    writer.AppendEpisode(buffer);
    writer.Finish(1.0, 0.0, 1);
  }
  FrameSensorRegistry().erase("zz_base_height");

  DatasetReader reader(path);
  EXPECT_EQ(reader.info().layout.images, capture.layout().images);
  SequenceBatch batch;
  reader.ReadSequence(0, 0, 4, &batch);
  const Eigen::MatrixXf& image = batch.Image("base_height");
  ASSERT_EQ(image.rows(), 6);
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 6; ++i) EXPECT_EQ(image(i, k), static_cast<float>(heights[k]) + i);
  }
  // The built-in images are still there, and an unknown one is refused by name.
  EXPECT_EQ(batch.Image(kDepthImage).rows(), 12 * 16);
  EXPECT_THROW(batch.Image("thermal"), DatasetError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hmloco
