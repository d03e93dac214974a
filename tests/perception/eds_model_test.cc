// The EDS model: shapes of the encoders/decoders at the real image sizes, inference step ==
// training sequence pass, gradients (directional finite differences in float) through
// encoders, fusion, GRU and head, save/load round trips and errors naming the file, per-env
// reset, and two tiny overfit runs (autoencoder and recurrent reconstructor).
#include "perception/eds/eds_model.h"

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "perception/eds/conv_autoencoder.h"
#include "perception/eds/eds_inference.h"
#include "perception/eds/image_preprocess.h"
#include "policy/nn/adam.h"
#include "policy/nn/hdf5_io.h"
#include "policy/nn/loss.h"
#include "policy/nn/random.h"
#include "tests/perception/tiny_eds_config.h"

namespace hmloco::eds {
namespace {

Matrix Random(int rows, int cols, std::mt19937_64& rng, double scale = 1.0, double mean = 0.0) {
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    m.data()[i] = static_cast<float>(mean + scale * nn::StandardNormal(rng));
  }
  return m;
}

std::string TempFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("hmloco_eds_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

using testing::TinyDepth;
using testing::TinyLidar;

EdsConfig TinyConfig() {
  EdsConfig c = testing::TinyConfig();
  c.height_offset = 0.05;
  c.height_scale = 0.2;
  c.state_mean.assign(15, 0.1);
  c.state_std.assign(15, 2.0);
  return c;
}

struct Frames {
  Matrix depth, lidar, state;
};

Frames RandomFrames(const EdsConfig& c, int n, std::mt19937_64& rng) {
  Frames f;
  f.depth = Random(c.depth.raw_dim(), n, rng, 0.5, 1.5);
  f.lidar = Random(c.lidar.raw_dim(), n, rng, 0.5, 1.5);
  f.state = Random(c.state_dim, n, rng);
  return f;
}

TEST(EdsModelTest, RealSizeEncodersAndDecodersHaveTheDocumentedShapes) {
  std::mt19937_64 rng(1);
  for (const ModalityConfig& m : {DefaultDepthConfig(), DefaultLidarConfig(true)}) {
    ConvAutoencoder ae(m, rng);
    const Matrix x = Random(m.net_dim(), 2, rng);
    const Matrix& y = ae.Forward(x);
    EXPECT_EQ(y.rows(), m.net_dim()) << m.name;
    EXPECT_EQ(y.cols(), 2);
    EXPECT_EQ(ae.latent().rows(), 256);
    EXPECT_EQ(ae.Backward(y - x).size(), 0);  // the first convolution has no input gradient
  }
  EXPECT_EQ(DefaultDepthConfig().height_at(4), 8);
  EXPECT_EQ(DefaultDepthConfig().width_at(4), 10);
  EXPECT_EQ(DefaultLidarConfig().height_at(4), 3);
  EXPECT_EQ(DefaultLidarConfig().width_at(4), 18);
  ConvEncoder depth(DefaultDepthConfig(), rng);
  EXPECT_EQ(depth.flat_dim(), 32 * 8 * 10);
}

TEST(EdsModelTest, PreprocessNormalizesChannelZeroAndPools) {
  ModalityConfig m = TinyDepth();
  m.raw_channels = 2;
  Matrix raw = Matrix::Zero(m.raw_dim(), 1);
  raw(0, 0) = 3.0f;        // (y=0, x=0): pooled with (0,1), (1,0), (1,1)
  raw(17, 0) = 1.0f;       // (y=1, x=1)
  raw(192 + 0, 0) = 1.0f;  // mask channel (y=0, x=0)
  Matrix net;
  PreprocessImages(m, raw, &net);
  ASSERT_EQ(net.rows(), 2 * 6 * 8);
  EXPECT_FLOAT_EQ(net(0, 0), (1.0f - 1.5f) / 1.5f);  // mean of 3, 0, 0, 1
  EXPECT_FLOAT_EQ(net(1, 0), -1.0f);                 // zeros: (0 - 1.5) / 1.5
  EXPECT_FLOAT_EQ(net(48, 0), 0.25f);                // mask pooled, not normalized
  EXPECT_THROW(PreprocessImages(m, Matrix::Zero(10, 1), &net), std::invalid_argument);
}

TEST(EdsModelTest, InferenceStepsEqualTheTrainingSequencePass) {
  const EdsConfig c = TinyConfig();
  EdsModel model(c, 3);
  std::mt19937_64 rng(4);
  const int steps = 4, batch = 3;
  const Frames f = RandomFrames(c, steps * batch, rng);
  const Matrix latents = model.Encode(&f.depth, &f.lidar);
  ASSERT_EQ(latents.rows(), 11);
  const Matrix h0 = Matrix::Zero(model.state_dim(), batch);
  const Matrix prev0 = Matrix::Zero(c.num_points(), batch);
  const Matrix pred = model.ForwardSequence(latents, f.state, steps, h0, prev0);
  ASSERT_EQ(pred.rows(), 12);
  ASSERT_EQ(pred.cols(), steps * batch);
  Matrix state = h0, prev = prev0;
  for (int t = 0; t < steps; ++t) {
    const Matrix d = f.depth.middleCols(t * batch, batch);
    const Matrix l = f.lidar.middleCols(t * batch, batch);
    const Matrix s = f.state.middleCols(t * batch, batch);
    model.Step(&d, &l, s, &state, &prev);
    EXPECT_LT((prev - pred.middleCols(t * batch, batch)).cwiseAbs().maxCoeff(), 1e-5) << t;
  }
  EXPECT_LT((state - model.final_state()).cwiseAbs().maxCoeff(), 1e-5);
}

// Directional derivative of L = MSE(pred, target) over one step (no fed-back prediction), with
// the encoders trainable so the gradient runs from the heightmap to the first convolution.
TEST(EdsModelTest, GradientsMatchDirectionalFiniteDifferences) {
  EdsConfig c = TinyConfig();
  EdsModel model(c, 5);
  model.set_encoders_trainable(true);
  std::mt19937_64 rng(6);
  const int batch = 3;
  const Frames f = RandomFrames(c, batch, rng);
  const Matrix h0 = Random(model.state_dim(), batch, rng, 0.3);
  const Matrix prev0 = Random(c.num_points(), batch, rng, 0.1);
  const Matrix target = Random(c.num_points(), batch, rng, 0.2);
  auto loss = [&](Matrix* grad) {
    const Matrix latents = model.Encode(&f.depth, &f.lidar);
    return nn::MseLoss(model.ForwardSequence(latents, f.state, 1, h0, prev0), target, grad);
  };
  model.ZeroGrad();
  Matrix grad;
  loss(&grad);
  model.EncoderBackward(model.BackwardSequence(grad));
  std::vector<nn::Param> params = model.Parameters();
  EXPECT_EQ(params.size(), 2u * 5 * 2 + 2 + 2 + 8 + 4);  // 2 encoders, fusion, norm, GRU, head
  for (nn::Param& p : params) {
    const Matrix dir =
        Random(static_cast<int>(p.value->rows()), static_cast<int>(p.value->cols()), rng);
    const double analytic = p.grad->cwiseProduct(dir).sum();
    const Matrix saved = *p.value;
    const double h = 1e-2;
    *p.value = saved + h * dir;
    const double lp = loss(nullptr);
    *p.value = saved - h * dir;
    const double lm = loss(nullptr);
    *p.value = saved;
    const double numeric = (lp - lm) / (2 * h);
    EXPECT_NEAR(analytic, numeric, 2e-2 * std::abs(numeric) + 1e-4) << p.name;
    EXPECT_NE(analytic, 0.0) << p.name;
  }
}

TEST(EdsModelTest, SaveLoadRoundTripGivesIdenticalOutputs) {
  const EdsConfig c = TinyConfig();
  auto model = std::make_unique<EdsModel>(c, 7);
  const std::string file = TempFile("roundtrip.h5");
  model->Save(file);
  auto loaded = EdsModel::Load(file);
  EXPECT_EQ(loaded->config().grid.nx, 4);
  EXPECT_EQ(loaded->config().lidar, c.lidar);
  EXPECT_EQ(loaded->config().state_std, c.state_std);
  EXPECT_DOUBLE_EQ(loaded->config().height_scale, 0.2);
  std::mt19937_64 rng(8);
  const Frames f = RandomFrames(c, 2, rng);
  Matrix s1 = Matrix::Zero(model->state_dim(), 2), p1 = Matrix::Zero(12, 2);
  Matrix s2 = s1, p2 = p1;
  for (int t = 0; t < 3; ++t) {
    model->Step(&f.depth, &f.lidar, f.state, &s1, &p1);
    loaded->Step(&f.depth, &f.lidar, f.state, &s2, &p2);
  }
  EXPECT_EQ(p1, p2);
  EXPECT_EQ(s1, s2);
  std::filesystem::remove(file);
}

TEST(EdsModelTest, SingleModalityModelsRoundTrip) {
  for (bool depth : {true, false}) {
    EdsConfig c = TinyConfig();
    c.use_depth = depth;
    c.use_lidar = !depth;
    EdsModel model(c, 9);
    const std::string file = TempFile("single.h5");
    model.Save(file);
    EdsInference a(file, 2);
    std::mt19937_64 rng(10);
    const Frames f = RandomFrames(c, 2, rng);
    const Matrix out = a.Step(depth ? &f.depth : nullptr, depth ? nullptr : &f.lidar, f.state);
    EXPECT_EQ(out.rows(), 12);
    EXPECT_EQ(a.model().config().latent_total(), depth ? 6 : 5);
    EXPECT_THROW(a.Step(depth ? nullptr : &f.depth, depth ? &f.lidar : nullptr, f.state),
                 std::invalid_argument);
    std::filesystem::remove(file);
  }
}

TEST(EdsModelTest, LoadErrorsNameTheFile) {
  const EdsConfig c = TinyConfig();
  EdsModel model(c, 11);
  const std::string file = TempFile("bad.h5");
  model.Save(file);
  {
    H5::H5File h5(file, H5F_ACC_RDWR);
    H5::Group head = h5.openGroup("head");
    nn::WriteMatrix(head, "0.weight", Eigen::MatrixXf::Zero(3, 3));  // expected (9 x 7)
  }
  try {
    EdsModel::Load(file);
    ADD_FAILURE() << "a wrong shape must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.weight"), std::string::npos) << e.what();
  }
  {
    H5::H5File h5(file, H5F_ACC_RDWR);
    h5.unlink("gru");
  }
  EXPECT_THROW(EdsModel::Load(file), std::runtime_error);
  try {
    EdsModel::Load(file + ".missing");
    ADD_FAILURE() << "a missing file must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file + ".missing"), std::string::npos);
  }
  std::mt19937_64 rng(12);
  ConvAutoencoder ae(TinyDepth(), rng);
  SaveAutoencoder(file, ae);
  EXPECT_THROW(EdsModel::Load(file), std::runtime_error);  // an autoencoder file
  std::filesystem::remove(file);
}

TEST(EdsModelTest, ResetEnvMatchesAFreshModel) {
  const EdsConfig c = TinyConfig();
  const std::string file = TempFile("reset.h5");
  EdsModel(c, 13).Save(file);
  EdsInference batch(file, 3);
  std::mt19937_64 rng(14);
  for (int t = 0; t < 3; ++t) {
    const Frames f = RandomFrames(c, 3, rng);
    batch.Step(&f.depth, &f.lidar, f.state);
  }
  const Frames f = RandomFrames(c, 3, rng);
  const std::vector<uint8_t> reset = {0, 1, 0};
  const Matrix out = batch.Step(&f.depth, &f.lidar, f.state, reset);
  EdsInference fresh(file, 3);
  const Matrix expected = fresh.Step(&f.depth, &f.lidar, f.state);
  EXPECT_LT((out.col(1) - expected.col(1)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT((out.col(0) - expected.col(0)).cwiseAbs().maxCoeff(), 1e-4);  // state carried
  EXPECT_GT((out.col(2) - expected.col(2)).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_EQ(batch.heightmap(), out);
  const std::vector<uint8_t> wrong = {1};
  EXPECT_THROW(batch.Step(&f.depth, &f.lidar, f.state, wrong), std::invalid_argument);
  std::filesystem::remove(file);
}

TEST(EdsModelTest, AutoencoderRoundTripAndEncoderTransfer) {
  std::mt19937_64 rng(15);
  ConvAutoencoder ae(TinyLidar(), rng);
  const std::string file = TempFile("ae.h5");
  SaveAutoencoder(file, ae);
  auto loaded = LoadAutoencoder(file);
  const Matrix x = Random(TinyLidar().net_dim(), 2, rng);
  EXPECT_EQ(Matrix(ae.Forward(x)), Matrix(loaded->Forward(x)));

  EdsModel model(TinyConfig(), 16);
  model.LoadEncoderFromAutoencoder(file);
  EXPECT_EQ(Matrix(model.lidar_encoder()->Forward(x)), Matrix(ae.encoder().Forward(x)));
  ModalityConfig other = TinyLidar();
  other.latent_dim = 4;
  ConvAutoencoder mismatched(other, rng);
  SaveAutoencoder(file, mismatched);
  EXPECT_THROW(model.LoadEncoderFromAutoencoder(file), std::runtime_error);
  std::filesystem::remove(file);
}

TEST(EdsModelTest, ConfigErrorsNameTheField) {
  EdsConfig c = TinyConfig();
  c.depth.downsample = 5;
  try {
    EdsModel model(c, 1);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "eds.depth.downsample");
  }
  c = TinyConfig();
  c.use_depth = c.use_lidar = false;
  EXPECT_THROW(EdsModel(c, 1), ConfigError);
  c = TinyConfig();
  c.state_std.assign(3, 1.0);
  EXPECT_THROW(EdsModel(c, 1), ConfigError);
}

TEST(EdsModelTest, AutoencoderReconstructsTinyImagesAfterFiftySteps) {
  std::mt19937_64 rng(17);
  ModalityConfig m = {.name = "depth",
                      .raw_height = 16,
                      .raw_width = 16,
                      .conv_channels = {4, 8, 8, 8},
                      .latent_dim = 16};
  ConvAutoencoder ae(m, rng);
  // Four smooth images: ramps along x and y and their negatives.
  Matrix x(256, 4);
  for (int y = 0; y < 16; ++y) {
    for (int i = 0; i < 16; ++i) {
      x(y * 16 + i, 0) = (i - 7.5f) / 8;
      x(y * 16 + i, 1) = (y - 7.5f) / 8;
      x(y * 16 + i, 2) = -(i - 7.5f) / 8;
      x(y * 16 + i, 3) = ((i + y) % 8 < 4) ? 0.5f : -0.5f;
    }
  }
  nn::AdamW opt(ae.Parameters(), {.lr = 3e-3, .weight_decay = 0.0});
  Matrix grad;
  const double initial = nn::MseLoss(ae.Forward(x), x, nullptr);
  double last = initial;
  for (int step = 0; step < 50; ++step) {
    opt.ZeroGrad();
    last = nn::MseLoss(ae.Forward(x), x, &grad);
    ae.Backward(grad);
    opt.Step();
  }
  last = nn::MseLoss(ae.Forward(x), x, nullptr);
  EXPECT_LT(last, 0.3 * initial) << "initial " << initial << " final " << last;
}

TEST(EdsModelTest, ReconstructorFitsATinySequence) {
  EdsConfig c = TinyConfig();
  c.use_depth = false;
  c.height_scale = 0.1;
  EdsModel model(c, 18);
  std::mt19937_64 rng(19);
  const int steps = 6, batch = 2;
  const Matrix latents = Random(c.latent_total(), steps * batch, rng);
  const Matrix state = Random(c.state_dim, steps * batch, rng);
  // Targets that depend on the whole past: a running mean of the first latent feature.
  Matrix target(c.num_points(), steps * batch);
  for (int b = 0; b < batch; ++b) {
    float sum = 0;
    for (int t = 0; t < steps; ++t) {
      sum += latents(0, t * batch + b);
      target.col(t * batch + b).setConstant(0.05f * sum / (t + 1));
    }
  }
  const Matrix h0 = Matrix::Zero(model.state_dim(), batch);
  const Matrix prev0 = Matrix::Zero(c.num_points(), batch);
  nn::AdamW opt(model.Parameters(), {.lr = 1e-2, .weight_decay = 0.0});
  Matrix grad;
  const double initial =
      nn::MseLoss(model.ForwardSequence(latents, state, steps, h0, prev0), target, nullptr);
  for (int it = 0; it < 60; ++it) {
    opt.ZeroGrad();
    nn::MseLoss(model.ForwardSequence(latents, state, steps, h0, prev0), target, &grad);
    model.BackwardSequence(grad);
    opt.Step();
  }
  const double final_loss =
      nn::MseLoss(model.ForwardSequence(latents, state, steps, h0, prev0), target, nullptr);
  EXPECT_LT(final_loss, 0.1 * initial) << "initial " << initial << " final " << final_loss;
}

}  // namespace
}  // namespace hmloco::eds
