// The `eds` heightmap source on a tiny random EDS and tiny sensors: its frames are the dataset's
// FrameCapture frames (clean depth; optionally the camera's noise), its outputs at frame steps are
// EdsInference::Step run by hand on the same frames, held between frames (as world heights),
// a reset env restarts like a fresh model while the others continue, 1 thread == 2 threads, a
// VecEnv with source eds steps hundreds of steps, and bad models / files / rates are refused
// naming heightmap.eds_model (or the field at fault).
#include "perception/eds/source/eds_heightmap_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "envs/heightmap/heightmap_source.h"
#include "envs/heightmap/heightmap_warp.h"
#include "envs/random.h"
#include "envs/terrain/uniform_rng.h"
#include "envs/vec_env.h"
#include "perception/dataset/frame_capture.h"
#include "perception/eds/eds_inference.h"
#include "perception/eds/eds_model.h"
#include "perception/eds/source/sensor_frame_batch.h"
#include "perception/sensor_noise.h"
#include "tests/envs/env_test_config.h"
#include "tests/perception/tiny_sensors.h"

namespace hmloco::eds {
namespace {

std::string TempFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("hmloco_eds_source_test_" + std::to_string(getpid()) + "_" + name))
      .string();
}

// A 5 x 3 heightmap grid (0.28 x 0.14 m at 0.07 m), 3 envs, short episodes (13 control steps,
// so time-outs fall between frames).
EnvConfig TinyEnvConfig(int threads = 2) {
  EnvConfig c = testing::SmallEnvConfig();
  c.num_envs = 3;
  c.threads = threads;
  c.episode_length_s = 0.26;
  c.heightmap.length = 0.28;
  c.heightmap.width = 0.14;
  c.heightmap.source = "eds";
  return c;
}

EdsConfig TinyEdsConfig(const SensorsConfig& s, int nx = 5, int ny = 3) {
  EdsConfig c;
  c.depth = {.name = "depth",
             .raw_channels = 1,
             .raw_height = s.depth.height,
             .raw_width = s.depth.width,
             .input_offset = 1.5,
             .input_scale = 1.5,
             .conv_channels = {2, 3, 3, 2},
             .latent_dim = 6};
  c.lidar = {.name = "lidar",
             .raw_channels = 2,
             .raw_height = s.range_image.height,
             .raw_width = s.range_image.width,
             .circular_width = true,
             .input_offset = 1.6,
             .input_scale = 1.4,
             .conv_channels = {2, 2, 3, 2},
             .latent_dim = 5};
  c.grid.nx = nx;
  c.grid.ny = ny;
  c.height_offset = 0.02;
  c.height_scale = 0.1;
  c.reconstructor.fusion_dim = 8;
  c.reconstructor.gru_hidden = 6;
  c.reconstructor.gru_layers = 2;
  c.reconstructor.head_hidden = 7;
  return c;
}

std::string SaveTinyModel(const std::string& name, const EdsConfig& config, uint64_t seed = 3) {
  const std::string file = TempFile(name);
  EdsModel(config, seed).Save(file);
  return file;
}

// Registers "eds" so that the next env built keeps a pointer to its source.
EdsHeightmapSource* g_source = nullptr;
void RegisterCapturingEds(const EdsSourceSettings& settings) {
  RegisterHeightmapSource(
      "eds", [settings](const HeightmapContext& context) -> std::unique_ptr<HeightmapSource> {
        auto source = std::make_unique<EdsHeightmapSource>(context, settings);
        g_source = source.get();
        return source;
      });
}

Eigen::MatrixXf RandomActions(int dim, int n, Rng& rng) {
  Eigen::MatrixXf a(dim, n);
  for (int k = 0; k < a.size(); ++k) a.data()[k] = static_cast<float>(rng.Uniform(-1.0, 1.0));
  return a;
}

class EdsSourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    settings_.sensors = TinySensors();
    settings_.frame_rate = 10.0;
    model_file_ = SaveTinyModel("model.h5", TinyEdsConfig(settings_.sensors));
  }
  void TearDown() override { std::filesystem::remove(model_file_); }

  EnvConfig Config(int threads = 2) const {
    EnvConfig c = TinyEnvConfig(threads);
    c.heightmap.eds_model = model_file_;
    return c;
  }

  EdsSourceSettings settings_;
  std::string model_file_;
};

TEST_F(EdsSourceTest, FramesAreTheDatasetsFramesOptionallyWithCameraNoise) {
  EnvConfig config = Config();
  config.heightmap.source = "ground_truth";
  VecEnv env(config);
  env.Reset();
  Rng rng(5);
  for (int t = 0; t < 3; ++t) env.Step(RandomActions(env.action_dim(), 3, rng));
  const uint64_t seed = 77;
  for (const bool noise : {false, true}) {
    const SensorsConfig& sensors = settings_.sensors;
    SensorFrameBatch batch(env.model(), sensors, env.terrain(), config.heightmap, 3, seed, true,
                           noise);
    const int e = 2;
    const RobotState& s = env.state(e);
    const BaseKinematics base{s.base_pos_w, s.base_quat_w, s.base_lin_vel_b, s.base_ang_vel_b};
    BaseKinematics moved = base;
    moved.pos_w += Eigen::Vector3d(0.3, -0.1, 0.02);
    batch.StartEpisode(e);
    batch.Capture(e, env.data(e), base);
    batch.Capture(e, env.data(e), moved);  // same poses, base moved: state relative to the first

    // The dataset's capture of env e (FrameCapture seed + e) on a 2-frame episode.
    auto grid = std::make_shared<const TerrainGrid>(env.model(),
                                                    mj_name2id(env.model(), mjOBJ_GEOM, "terrain"));
    FrameCapture capture(env.model(), grid, sensors, env.terrain(), config.heightmap, seed + e);
    EpisodeBuffer buffer;
    buffer.Allocate(capture.layout(), 2);
    capture.Capture(env.data(e), base, &buffer);
    capture.Capture(env.data(e), moved, &buffer);
    const ImageChannel& d = capture.layout().Image(kDepthImage);
    const int range_size = capture.layout().Image(kRangeImage).size();
    Eigen::MatrixXf depth(d.rows, d.cols);
    for (int r = 0; r < d.rows; ++r) {
      for (int c = 0; c < d.cols; ++c) {
        depth(r, c) = buffer.image(kDepthImage)[d.size() + r * d.cols + c];
      }
    }
    const Eigen::MatrixXf clean = depth;
    if (noise) {
      // The camera's noise on both images from env e's stream (the batch noised the first too).
      Rng depth_rng(MixSeed(seed + e, kDepthNoiseStream));
      DepthNoiseModel model(sensors.depth_noise, d.rows, d.cols, sensors.depth.max_range);
      Eigen::MatrixXf first(d.rows, d.cols);
      for (int r = 0; r < d.rows; ++r) {
        for (int c = 0; c < d.cols; ++c) first(r, c) = buffer.image(kDepthImage)[r * d.cols + c];
      }
      model.Apply(depth_rng, &first);
      model.Apply(depth_rng, &depth);
    }
    for (int r = 0; r < d.rows; ++r) {
      for (int c = 0; c < d.cols; ++c) {
        ASSERT_EQ(batch.depth()(r * d.cols + c, e), depth(r, c)) << r << " " << c;
      }
    }
    EXPECT_EQ(noise, depth != clean);
    for (int i = 0; i < range_size; ++i) {
      ASSERT_EQ(batch.lidar()(i, e), buffer.image(kRangeImage)[range_size + i]) << i;
      ASSERT_EQ(batch.lidar()(range_size + i, e), buffer.image(kRangeMaskImage)[range_size + i])
          << i;
    }
    for (int i = 0; i < kDatasetStateDim; ++i) {
      EXPECT_EQ(batch.state()(i, e), buffer.state[kDatasetStateDim + i]) << i;
    }
    // Second frame: position relative to the first, in its yaw frame (norm preserved).
    EXPECT_NEAR(batch.state().col(e).segment(6, 3).norm(), std::sqrt(0.09 + 0.01 + 0.0004), 1e-5);
    EXPECT_TRUE(batch.depth().col(0).isZero());  // other envs untouched
    // Later frames stay relative to the episode's first; StartEpisode takes a new origin.
    moved.pos_w += Eigen::Vector3d(0.0, 0.0, 0.1);
    batch.Capture(e, env.data(e), moved);
    EXPECT_NEAR(batch.state().col(e).segment(6, 3).norm(), std::sqrt(0.09 + 0.01 + 0.0144), 1e-5);
    batch.StartEpisode(e);
    batch.Capture(e, env.data(e), moved);
    EXPECT_NEAR(batch.state().col(e).segment(6, 3).norm(), 0.0, 1e-6);
  }
}

// The source inside a VecEnv against EdsInference run by hand on the source's own frames with
// the reset flags of the envs' episode ends; one extra reset by hand (env 1 at step 7).
TEST_F(EdsSourceTest, MatchesHandRunInferenceHeldBetweenFramesAndResetsOneEnv) {
  RegisterCapturingEds(settings_);
  const EnvConfig config = Config();
  VecEnv env(config);
  EdsHeightmapSource* source = g_source;
  ASSERT_NE(source, nullptr);
  ASSERT_EQ(source->steps_per_frame(), 5);
  const int n = env.num_envs(), np = env.spec().heightmap_grid.num_points();
  const double clip = config.heightmap.clip;
  EdsInference hand(EdsModel::Load(model_file_), n);
  std::vector<uint8_t> pending(n, 1);
  std::vector<double> frame_z(n, 0.0);
  std::vector<PlanarPose> frame_pose(n);
  Rng rng(9);
  int frames = 0, zero_checks = 0, held_checks = 0, fresh_checks = 0, timeouts = 0;
  env.Reset();
  for (int t = 0; t <= 40; ++t) {
    if (t > 0) {
      if (t == 7) {
        source->Reset(1);  // as env 1's worker thread would at an episode end
        pending[1] = 1;
      }
      env.Step(RandomActions(env.action_dim(), n, rng) * 0.3f);
      for (int e = 0; e < n; ++e) {
        if (env.dones()[e] > 0) {
          pending[e] = 1;
          timeouts += env.time_outs()[e] > 0;
        }
      }
    }
    const Eigen::MatrixXd& out = env.heightmap();
    if (t % 5 == 0) {
      ++frames;
      const SensorFrameBatch& f = source->frames();
      const std::vector<uint8_t> flags = pending;
      const Matrix& expected = hand.Step(&f.depth(), &f.lidar(), f.state(), flags);
      ASSERT_TRUE(source->inference().heightmap() == expected) << "step " << t;
      ASSERT_TRUE(source->inference().gru_state() == hand.gru_state()) << "step " << t;
      for (int e = 0; e < n; ++e) {
        frame_z[e] = env.state(e).base_pos_w.z();
        frame_pose[e] = {env.state(e).base_pos_w.head<2>(), env.state(e).base_yaw};
        for (int i = 0; i < np; ++i) {
          ASSERT_EQ(out(i, e), std::clamp(static_cast<double>(expected(i, e)), -clip, clip));
        }
        if (flags[e]) {
          // A reset env restarts like a fresh model on the same frame.
          EdsInference fresh(EdsModel::Load(model_file_), 1);
          const Matrix depth = f.depth().col(e), lidar = f.lidar().col(e), state = f.state().col(e);
          fresh.Step(&depth, &lidar, state);
          EXPECT_LT((fresh.heightmap().col(0) - expected.col(e)).cwiseAbs().maxCoeff(), 1e-5);
          EXPECT_LT((fresh.gru_state().col(0) - hand.gru_state().col(e)).cwiseAbs().maxCoeff(),
                    1e-5);
          EXPECT_NEAR(f.state().col(e).segment(6, 3).norm(), 0.0, 1e-6);  // its new start
          ++fresh_checks;
        }
      }
      if (t == 10) {
        // Env 1 was reset by hand at step 7 only: the others' GRU states carry on (non-zero).
        EXPECT_TRUE(flags[1] && !flags[0] && !flags[2]);
        EXPECT_GT(hand.gru_state().col(0).cwiseAbs().maxCoeff(), 0.0f);
      }
      std::fill(pending.begin(), pending.end(), 0);
    } else {
      for (int e = 0; e < n; ++e) {
        if (pending[e]) {  // reset since the last frame: 0 until its first frame
          EXPECT_TRUE(out.col(e).isZero()) << "step " << t << " env " << e;
          ++zero_checks;
          continue;
        }
        // Held: the frame's prediction moved to where the base is now (heightmap_warp_test
        // checks the warp), as world heights referenced to the current base z.
        const RobotState& now = env.state(e);
        const Eigen::VectorXf prediction = hand.heightmap().col(e);
        Eigen::VectorXd warped(np);
        WarpHeightmap(env.spec().heightmap_grid, prediction.data(), frame_pose[e],
                      {now.base_pos_w.head<2>(), now.base_yaw}, warped.data());
        EXPECT_GT((now.base_pos_w.head<2>() - frame_pose[e].xy).norm(), 0.0);  // it moved
        const double dz = frame_z[e] - now.base_pos_w.z();
        for (int i = 0; i < np; ++i) {
          const double held = warped(i);
          ASSERT_EQ(out(i, e), std::clamp(held + dz, -clip, clip)) << "step " << t;
          if (std::abs(held + dz) < clip) {
            ASSERT_NEAR(out(i, e) + env.state(e).base_pos_w.z(), held + frame_z[e], 1e-12);
          }
        }
        ++held_checks;
      }
    }
  }
  EXPECT_EQ(source->frames_run(), frames);
  EXPECT_GT(timeouts, 0);
  EXPECT_GT(zero_checks, 0);
  EXPECT_GT(held_checks, 0);
  EXPECT_GE(fresh_checks, n + 1);
  EXPECT_GT(env.heightmap().cwiseAbs().maxCoeff(), 0.0);
}

TEST_F(EdsSourceTest, OneThreadEqualsTwoThreads) {
  RegisterEdsHeightmapSource(settings_);
  VecEnv one(Config(1)), two(Config(2));
  one.Reset();
  two.Reset();
  Rng rng(11);
  for (int t = 0; t < 23; ++t) {
    const Eigen::MatrixXf a = RandomActions(one.action_dim(), one.num_envs(), rng);
    one.Step(a);
    two.Step(a);
    ASSERT_TRUE(one.heightmap() == two.heightmap()) << "step " << t;
    ASSERT_TRUE(one.policy_obs() == two.policy_obs()) << "step " << t;
  }
}

// The registry entry as app/env_factory.cc registers it: hundreds of steps, every value finite
// and within the clip, the policy observation carrying the source's values.
TEST_F(EdsSourceTest, VecEnvWithEdsSourceSteps) {
  RegisterEdsHeightmapSource(settings_);
  EnvConfig config = Config();
  config.num_envs = 4;
  config.episode_length_s = 2.0;
  VecEnv env(config);
  EXPECT_EQ(env.spec().heightmap_source, "eds");
  env.Reset();
  Rng rng(13);
  for (int t = 0; t < 300; ++t) {
    env.Step(RandomActions(env.action_dim(), env.num_envs(), rng));
    ASSERT_TRUE(env.heightmap().allFinite()) << t;
    ASSERT_LE(env.heightmap().cwiseAbs().maxCoeff(), config.heightmap.clip) << t;
    ASSERT_TRUE(env.policy_obs().allFinite()) << t;
  }
  EXPECT_FALSE(env.heightmap().isApprox(env.heightmap_ground_truth()));
}

// heightmap.eds_env_share: the first round(share * num_envs) envs read what they read with share 1,
// the others the ground truth.
TEST_F(EdsSourceTest, AShareBelowOnePutsTheFirstEnvsOnTheEdsAndTheRestOnTheGroundTruth) {
  RegisterCapturingEds(settings_);
  const EnvConfig full_config = Config();
  EnvConfig mixed_config = full_config;
  mixed_config.heightmap.eds_env_share = 0.6;  // 3 envs -> 2 on the EDS
  VecEnv full(full_config);
  VecEnv mixed(mixed_config);
  ASSERT_EQ(g_source->eds_envs(), 2);
  full.Reset();
  mixed.Reset();
  Rng rng(17);
  int compared = 0;
  for (int t = 0; t < 23; ++t) {
    const Eigen::MatrixXf a = RandomActions(full.action_dim(), full.num_envs(), rng) * 0.3f;
    full.Step(a);
    mixed.Step(a);
    for (int e = 0; e < 2; ++e) {
      // The same frames and model, another batch width: equal up to the GEMM's summation order.
      ASSERT_LT((mixed.heightmap().col(e) - full.heightmap().col(e)).cwiseAbs().maxCoeff(), 1e-5)
          << "step " << t << " env " << e;
      compared += !full.heightmap().col(e).isZero();
    }
    ASSERT_TRUE(mixed.heightmap().col(2) == mixed.heightmap_ground_truth().col(2)) << t;
    ASSERT_FALSE(full.heightmap().col(2) == full.heightmap_ground_truth().col(2)) << t;
  }
  EXPECT_GT(compared, 20);
}

void ExpectConfigError(const EnvConfig& config, const std::string& path,
                       const std::vector<std::string>& parts) {
  try {
    VecEnv env(config);
    ADD_FAILURE() << "no error for " << path;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), path) << e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  }
}

// eds_model: random times the closed loop without a trained file: the default architecture,
// sized to the env's grid and sensors, steps like a loaded model.
TEST_F(EdsSourceTest, RandomModelOfTheDefaultArchitectureStepsWithoutAFile) {
  RegisterCapturingEds(settings_);
  EnvConfig config = Config(1);
  config.heightmap.eds_model = kRandomEdsModel;
  VecEnv env(config);
  ASSERT_NE(g_source, nullptr);
  EXPECT_EQ(g_source->inference().config().reconstructor.gru_hidden, EdsConfig().reconstructor.gru_hidden);
  EXPECT_EQ(g_source->inference().config().depth.raw_width, settings_.sensors.depth.width);
  env.Reset();
  Rng rng(3);
  for (int t = 0; t < 12; ++t) {
    env.Step(RandomActions(env.action_dim(), env.num_envs(), rng));
    ASSERT_TRUE(env.heightmap().allFinite()) << t;
  }
}

TEST_F(EdsSourceTest, RefusesBadModelsFilesAndRates) {
  RegisterEdsHeightmapSource(settings_);
  EnvConfig config = Config();

  const std::string other_grid = SaveTinyModel("grid.h5", TinyEdsConfig(settings_.sensors, 4, 3));
  config.heightmap.eds_model = other_grid;
  ExpectConfigError(config, "heightmap.eds_model", {other_grid, "4 x 3", "5 x 3"});

  SensorsConfig big = settings_.sensors;
  big.depth.width = 20;
  const std::string other_depth = SaveTinyModel("depth.h5", TinyEdsConfig(big));
  config.heightmap.eds_model = other_depth;
  ExpectConfigError(config, "heightmap.eds_model", {other_depth, "1 x 12 x 20", "sensors.depth"});

  const std::string missing = TempFile("missing.h5");
  config.heightmap.eds_model = missing;
  ExpectConfigError(config, "heightmap.eds_model", {missing, "does not exist"});

  const std::string not_a_model = TempFile("text.h5");
  std::ofstream(not_a_model) << "not hdf5\n";
  config.heightmap.eds_model = not_a_model;
  ExpectConfigError(config, "heightmap.eds_model", {not_a_model});

  config.heightmap.eds_model = "";
  ExpectConfigError(config, "heightmap.eds_model", {"model file"});

  config.heightmap.eds_model = model_file_;
  EdsSourceSettings odd = settings_;
  odd.frame_rate = 7.0;  // 50 / 7 control steps
  RegisterEdsHeightmapSource(odd);
  ExpectConfigError(config, "dataset.frame_rate", {"7"});

  for (const std::string& f : {other_grid, other_depth, not_a_model}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace hmloco::eds
