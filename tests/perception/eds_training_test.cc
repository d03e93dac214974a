// EDS training: the stage-1 corruption (noise std, occluded share), the edge-aware loss against
// a hand count and its gradient by central differences (double), and tiny end-to-end runs of
// both trainers on a synthetic dataset: the validation loss falls, the best files load and
// reproduce the trained models' figures, the normalization is the train split's, and encoders
// without an autoencoder file train from scratch with a warning.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "perception/dataset/dataset_reader.h"
#include "perception/dataset/dataset_writer.h"
#include "perception/eds/conv_autoencoder.h"
#include "perception/eds/eds_model.h"
#include "perception/eds/training/autoencoder_trainer.h"
#include "perception/eds/training/edge_loss.h"
#include "perception/eds/training/eds_trainer.h"
#include "perception/eds/training/image_corruption.h"
#include "tests/perception/builtin_layout.h"

namespace hmloco::eds {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hmloco_eds_training_" + name + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

DatasetLayout TinyLayout() { return BuiltinLayout(12, 16, 8, 24, 5, 4); }

// Smooth, learnable frames: every array is a function of a per-frame phase.
void WriteTinyDataset(const std::string& path, int episodes, int frames) {
  DatasetMetadata meta;
  meta.layout = TinyLayout();
  meta.sequence_length = frames;
  meta.terrain_types = {"flat"};
  meta.sensors_config = "{}";
  meta.grid_resolution = 0.1;
  DatasetWriter writer(path, meta, {1, 4});
  EpisodeBuffer b;
  const DatasetLayout& l = meta.layout;
  b.Allocate(l, frames);
  for (int e = 0; e < episodes; ++e) {
    b.Clear();
    for (int f = 0; f < frames; ++f) {
      const double phase = 0.3 * f + 0.7 * e;
      const ImageChannel &depth = l.Image(kDepthImage), &range = l.Image(kRangeImage);
      for (int y = 0; y < depth.rows; ++y) {
        for (int x = 0; x < depth.cols; ++x) {
          b.image(kDepthImage)[f * depth.size() + y * depth.cols + x] =
              static_cast<float>(1.2 + 0.4 * std::sin(0.5 * x + phase) + 0.02 * y);
        }
      }
      for (int y = 0; y < range.rows; ++y) {
        for (int x = 0; x < range.cols; ++x) {
          const int i = f * range.size() + y * range.cols + x;
          b.image(kRangeImage)[i] = static_cast<float>(1.5 + 0.3 * std::cos(0.25 * x + phase));
          b.image(kRangeMaskImage)[i] = static_cast<float>((x + y) % 5 != 0);
        }
      }
      for (int i = 0; i < 15; ++i) b.state[f * 15 + i] = static_cast<float>(std::sin(phase + i));
      for (int iy = 0; iy < l.grid.ny; ++iy) {
        for (int ix = 0; ix < l.grid.nx; ++ix) {
          b.heightmap[f * l.grid_size() + iy * l.grid.nx + ix] =
              static_cast<float>(0.05 * std::sin(0.8 * ix + phase) + 0.01 * iy - 0.3);
        }
      }
      b.terrain[f * 2] = 0;
      b.terrain[f * 2 + 1] = 0;
      ++b.frames;
    }
    writer.AppendEpisode(b);
  }
  writer.Finish(0.7, 0.15, 3);
}

AutoencoderTrainConfig TinyAutoencoderConfig(int epochs) {
  AutoencoderTrainConfig c;
  c.optim.epochs = epochs;
  c.optim.batch_size = 8;
  c.optim.lr = 3e-3;
  c.optim.threads = 1;
  for (ModalityConfig* m : {&c.depth, &c.lidar}) {
    m->conv_channels = {4, 4, 4, 4};
    m->latent_dim = 8;
  }
  c.depth.downsample = 2;  // 12 x 16 -> 6 x 8
  c.lidar_mask_channel = true;
  c.preview_frames = 2;
  return c;
}

// The trainer's inputs without recorded depth noise (only the noisy-copies test sets it).
EdsTrainInputs Inputs(bool use_depth, bool use_lidar, const std::string& depth_ae,
                      const std::string& lidar_ae) {
  EdsTrainInputs in;
  in.use_depth = use_depth;
  in.use_lidar = use_lidar;
  in.depth_autoencoder = depth_ae;
  in.lidar_autoencoder = lidar_ae;
  return in;
}

EdsTrainConfig TinyEdsConfig(int epochs) {
  EdsTrainConfig c;
  c.optim.epochs = epochs;
  c.optim.batch_size = 4;
  c.optim.lr = 3e-3;
  c.optim.threads = 1;
  c.seq_len = 4;
  c.reconstructor.fusion_dim = 16;
  c.reconstructor.gru_hidden = 16;
  c.reconstructor.head_hidden = 16;
  c.samples_per_epoch = 160;  // 40 windows, 10 steps
  return c;
}

TEST(ImageCorruption, NoiseStdAndOccludedShareWithinBounds) {
  ModalityConfig m = DefaultLidarConfig(true);  // 2 channels: range + mask
  m.raw_height = 40;
  m.raw_width = 60;
  const int hw = m.raw_height * m.raw_width, frames = 300;
  nn::Matrix x(m.raw_dim(), frames);
  x.topRows(hw).setConstant(1.0f);
  x.bottomRows(hw).setConstant(1.0f);
  CorruptionConfig c;  // 1 cm, <= 3 %, <= 3 rectangles
  std::mt19937_64 rng(7);
  const int64_t occluded = CorruptImages(m, c, rng, &x);
  double sum = 0, sq = 0, max_share = 0, share_sum = 0;
  int64_t count = 0, zeros = 0;
  for (int n = 0; n < frames; ++n) {
    int frame_zeros = 0;
    for (int i = 0; i < hw; ++i) {
      const double v = x(i, n), mask = x(hw + i, n);
      if (v == 0) {
        ++frame_zeros;
        EXPECT_EQ(mask, 0.0) << "an occluded pixel is unmeasured in every channel";
      } else {
        EXPECT_EQ(mask, 1.0) << "the mask channel gets no noise";
        sum += v - 1.0;
        sq += (v - 1.0) * (v - 1.0);
        ++count;
      }
    }
    zeros += frame_zeros;
    const double share = double(frame_zeros) / hw;
    max_share = std::max(max_share, share);
    share_sum += share;
  }
  EXPECT_EQ(zeros, occluded);
  EXPECT_LE(max_share, c.occlusion_max_share);
  // share ~ U(0, 3 %) up to the rectangles' rounding and overlaps: mean a little under 1.5 %.
  EXPECT_GT(share_sum / frames, 0.008);
  EXPECT_LT(share_sum / frames, 0.016);
  const double mean = sum / count, std = std::sqrt(sq / count - mean * mean);
  EXPECT_NEAR(mean, 0.0, 2e-4);
  EXPECT_NEAR(std, 0.01, 2e-4);  // ~700k samples: the std estimate is good to ~0.1 %

  // Off: nothing changes.
  nn::Matrix y = nn::Matrix::Constant(m.raw_dim(), 3, 2.0f);
  const nn::Matrix before = y;
  CorruptImages(m, {.noise_std = 0.0, .occlusion_max_share = 0.0}, rng, &y);
  EXPECT_EQ(y, before);
}

TEST(EdgeLoss, StepAgainstFlatPredictionCountsTheJumpPairs) {
  // 4 x 3 grid, the target steps by h between ix = 1 and ix = 2 in every row.
  const int nx = 4, ny = 3;
  const double h = 0.2;
  Eigen::MatrixXd target = Eigen::MatrixXd::Zero(nx * ny, 1), pred = target;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 2; ix < nx; ++ix) target(iy * nx + ix, 0) = h;
  }
  // Pairs: x (nx-1)*ny = 9, y nx*(ny-1) = 8; only the 3 x pairs across the step differ.
  EXPECT_NEAR(EdgeDifferenceL1Loss<double>(pred, target, nx, ny, nullptr), 3 * h / 17, 1e-12);
  EXPECT_NEAR(EdgeDifferenceL1Loss<double>(target, target, nx, ny, nullptr), 0.0, 1e-15);
  // A constant offset has the same differences: no edge cost, only MSE.
  const Eigen::MatrixXd shifted = (target.array() + 0.1).matrix();
  const HeightmapLossValue v = HeightmapLoss<double>(shifted, target, nx, ny, 0.5, nullptr);
  EXPECT_NEAR(v.edge, 0.0, 1e-12);
  EXPECT_NEAR(v.mse, 0.01, 1e-12);
  EXPECT_NEAR(v.total, 0.01, 1e-12);
}

// L1: the mean absolute error, whatever the sign; MSE is reported beside it as the metric.
TEST(EdgeLoss, L1PixelTermIsTheMeanAbsoluteError) {
  Eigen::MatrixXd pred(4, 1), target = Eigen::MatrixXd::Zero(4, 1);
  pred << 0.1, -0.3, 0.0, 0.2;
  const HeightmapLossValue v = HeightmapLoss<double>(pred, target, 2, 2, 0.0, nullptr,
                                                     PixelLoss::kL1);
  EXPECT_DOUBLE_EQ(v.pixel, 0.6 / 4);
  EXPECT_DOUBLE_EQ(v.total, v.pixel);
  EXPECT_DOUBLE_EQ(v.mse, (0.01 + 0.09 + 0.04) / 4);
}

TEST(EdgeLoss, GradientMatchesCentralDifferences) {
  const int nx = 5, ny = 4, n = 3;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.1);
  Eigen::MatrixXd pred(nx * ny, n), target(nx * ny, n);
  for (Eigen::Index i = 0; i < pred.size(); ++i) {
    pred.data()[i] = g(rng);
    target.data()[i] = g(rng);
  }
  for (const auto& [weight, pixel] : {std::pair{0.0, PixelLoss::kMse}, {0.7, PixelLoss::kMse},
                                      {0.0, PixelLoss::kL1}, {0.7, PixelLoss::kL1}}) {
    Eigen::MatrixXd grad;
    HeightmapLoss<double>(pred, target, nx, ny, weight, &grad, pixel);
    ASSERT_EQ(grad.rows(), pred.rows());
    ASSERT_EQ(grad.cols(), pred.cols());
    // Random values: no difference is within 1e-6 of a kink of |.|, so the loss is smooth there.
    const double eps = 1e-7;
    for (Eigen::Index i = 0; i < pred.size(); ++i) {
      Eigen::MatrixXd p = pred, m = pred;
      p.data()[i] += eps;
      m.data()[i] -= eps;
      const double fd = (HeightmapLoss<double>(p, target, nx, ny, weight, nullptr, pixel).total -
                         HeightmapLoss<double>(m, target, nx, ny, weight, nullptr, pixel).total) /
                        (2 * eps);
      EXPECT_NEAR(grad.data()[i], fd, 1e-7)
          << "element " << i << ", weight " << weight << ", l1 " << (pixel == PixelLoss::kL1);
    }
  }
}

class TinyTraining : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(TempDir("e2e"));
    dataset_ = new std::string((*dir_ / "tiny.h5").string());
    WriteTinyDataset(*dataset_, 10, 12);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete dataset_;
  }
  // Trains (once per modality) and returns the best autoencoder file.
  static std::string Autoencoder(const std::string& modality) {
    const std::string file = (*dir_ / ("ae_" + modality + ".h5")).string();
    if (!fs::exists(file)) {
      DatasetReader reader(*dataset_);
      AutoencoderTrainer trainer(reader, modality, TinyAutoencoderConfig(1));
      trainer.Train(file, {});
    }
    return file;
  }
  static fs::path* dir_;
  static std::string* dataset_;
};
fs::path* TinyTraining::dir_ = nullptr;
std::string* TinyTraining::dataset_ = nullptr;

TEST_F(TinyTraining, AutoencoderValidationLossFallsAndTheBestFileReproducesIt) {
  DatasetReader reader(*dataset_);
  AutoencoderTrainer trainer(reader, "depth", TinyAutoencoderConfig(2));
  EXPECT_EQ(trainer.modality().height(), 6);
  EXPECT_EQ(trainer.modality().width(), 8);
  int train_frames = 0;
  for (int e : reader.Episodes(DatasetSplit::kTrain)) train_frames += reader.EpisodeLength(e);
  EXPECT_EQ(trainer.num_train_frames(), train_frames);
  const std::string best = (*dir_ / "ae_test.h5").string();
  std::vector<EpochStats> seen;
  const TrainResult r = trainer.Train(best, [&](const EpochStats& s) { seen.push_back(s); });
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1].epoch, 2);
  EXPECT_EQ(seen[1].epochs, 2);
  EXPECT_GE(seen[1].elapsed, seen[0].elapsed);
  EXPECT_LT(r.epochs.back().val_loss, r.initial_val_loss);
  EXPECT_LT(r.best_val_loss, r.initial_val_loss);
  EXPECT_TRUE(seen[r.best_epoch - 1].best);
  std::unique_ptr<ConvAutoencoder> loaded = LoadAutoencoder(best);
  EXPECT_EQ(loaded->config(), trainer.modality());
  EXPECT_NEAR(trainer.Evaluate(*loaded), r.best_val_loss, 1e-6 * r.best_val_loss);
  const std::vector<AutoencoderPreview> previews = trainer.Preview(*loaded, 2);
  ASSERT_EQ(previews.size(), 2u);
  EXPECT_EQ(previews[0].clean.rows(), 6);
  EXPECT_EQ(previews[0].reconstruction.cols(), 8);
  // The clean preview is the dataset's depth (pooled), back in metres: 0.8 .. 1.8 m.
  EXPECT_GT(previews[0].clean.minCoeff(), 0.7f);
  EXPECT_LT(previews[0].clean.maxCoeff(), 1.9f);
}

TEST_F(TinyTraining, ReconstructorOnFrozenEncodersLearnsAndItsFileReproducesIt) {
  const std::string depth_ae = Autoencoder("depth"), lidar_ae = Autoencoder("lidar");
  DatasetReader reader(*dataset_);
  EdsTrainer trainer(reader, Inputs(true, true, depth_ae, lidar_ae), TinyEdsConfig(3),
                     TinyAutoencoderConfig(1));
  EXPECT_FALSE(trainer.encoders_trainable());
  EXPECT_TRUE(trainer.warnings().empty());
  const EdsConfig& cfg = trainer.model().config();
  EXPECT_EQ(cfg.grid.nx, 5);
  EXPECT_EQ(cfg.grid.ny, 4);
  EXPECT_EQ(cfg.lidar.raw_channels, 2);  // from the autoencoder file
  // Normalization: the train split's statistics.
  double sum = 0, state0 = 0;
  int64_t frames = 0;
  SequenceBatch batch;
  for (int e : reader.Episodes(DatasetSplit::kTrain)) {
    reader.ReadSequence(e, 0, reader.EpisodeLength(e), &batch);
    sum += batch.heightmap.cast<double>().sum();
    state0 += batch.state.row(0).cast<double>().sum();
    frames += batch.length;
  }
  EXPECT_NEAR(cfg.height_offset, sum / (frames * 20), 1e-6);
  EXPECT_NEAR(cfg.state_mean[0], state0 / frames, 1e-6);
  EXPECT_GT(cfg.height_scale, 0.01);
  // Val windows: 2 validation episodes of 12 frames, 3 windows of 4 each.
  EXPECT_EQ(trainer.num_val_windows(),
            3 * static_cast<int>(reader.Episodes(DatasetSplit::kVal).size()));

  const std::string best = (*dir_ / "eds_frozen.h5").string();
  const TrainResult r = trainer.Train(best, {});
  ASSERT_EQ(r.epochs.size(), 3u);
  EXPECT_LT(r.best_val_loss, r.initial_val_loss);
  std::unique_ptr<EdsModel> loaded = EdsModel::Load(best);
  EXPECT_EQ(loaded->config().height_offset, cfg.height_offset);
  ASSERT_EQ(loaded->config().state_std.size(), cfg.state_std.size());
  for (size_t i = 0; i < cfg.state_std.size(); ++i) {  // stored as float
    EXPECT_NEAR(loaded->config().state_std[i], cfg.state_std[i], 1e-6 * cfg.state_std[i]);
  }
  const EdsValMetrics v = trainer.Evaluate(*loaded);
  EXPECT_NEAR(v.loss, r.best_val_loss, 1e-6 * r.best_val_loss);
  EXPECT_NEAR(r.epochs[r.best_epoch - 1].val_mae, v.mae, 1e-6);

  // The last epoch's model through its own file: identical outputs, column by column.
  const std::string last = (*dir_ / "eds_last.h5").string();
  trainer.model().Save(last);
  std::unique_ptr<EdsModel> reloaded = EdsModel::Load(last);
  nn::Matrix depth = (nn::Matrix::Random(cfg.depth.raw_dim(), 6).array() * 0.5f + 1.5f).matrix();
  nn::Matrix lidar = (nn::Matrix::Random(cfg.lidar.raw_dim(), 6).array() * 0.5f + 1.5f).matrix();
  nn::Matrix state = nn::Matrix::Random(15, 6);
  const nn::Matrix h0 = nn::Matrix::Zero(trainer.model().state_dim(), 2);
  const nn::Matrix prev0 = nn::Matrix::Zero(20, 2);
  const nn::Matrix lat_a = trainer.model().Encode(&depth, &lidar);
  const nn::Matrix out_a = trainer.model().ForwardSequence(lat_a, state, 3, h0, prev0);
  const nn::Matrix lat_b = reloaded->Encode(&depth, &lidar);
  const nn::Matrix out_b = reloaded->ForwardSequence(lat_b, state, 3, h0, prev0);
  EXPECT_EQ(lat_a, lat_b);
  EXPECT_EQ(out_a, out_b);
}

TEST_F(TinyTraining, EncodersWithoutAutoencoderTrainFromScratchWithAWarning) {
  const std::string depth_ae = Autoencoder("depth");
  DatasetReader reader(*dataset_);
  // LiDAR only, no file: the encoder trains. With the edge-aware term on.
  EdsTrainConfig edge = TinyEdsConfig(2);
  edge.loss.edge_weight = 0.5;
  EdsTrainer scratch(reader, Inputs(false, true, "", ""), edge, TinyAutoencoderConfig(1));
  ASSERT_EQ(scratch.warnings().size(), 1u);
  EXPECT_NE(scratch.warnings()[0].find("lidar"), std::string::npos);
  EXPECT_TRUE(scratch.encoders_trainable());
  const nn::Matrix before = *scratch.model().lidar_encoder()->Parameters()[0].value;
  const std::string best = (*dir_ / "eds_scratch.h5").string();
  const TrainResult r = scratch.Train(best, {});
  EXPECT_LT(r.best_val_loss, r.initial_val_loss);
  EXPECT_NE(*scratch.model().lidar_encoder()->Parameters()[0].value, before);
  std::unique_ptr<EdsModel> loaded = EdsModel::Load(best);
  EXPECT_FALSE(loaded->config().use_depth);
  const EdsValMetrics v = scratch.Evaluate(*loaded);
  EXPECT_NEAR(v.loss, r.best_val_loss, 1e-6 * r.best_val_loss);
  EXPECT_GT(v.loss, v.mse * 1.01);  // the objective includes the edge term

  // Depth with its file and finetune_encoders: trainable, no warning.
  EdsTrainConfig finetune = TinyEdsConfig(1);
  finetune.finetune_encoders = true;
  EdsTrainer tuned(reader, Inputs(true, false, depth_ae, ""), finetune, TinyAutoencoderConfig(1));
  EXPECT_TRUE(tuned.warnings().empty());
  EXPECT_TRUE(tuned.encoders_trainable());
  const nn::Matrix pretrained = *tuned.model().depth_encoder()->Parameters()[0].value;
  EXPECT_EQ(pretrained, *LoadAutoencoder(depth_ae)->encoder().Parameters()[0].value);
  tuned.Train((*dir_ / "eds_tuned.h5").string(), {});
  EXPECT_NE(*tuned.model().depth_encoder()->Parameters()[0].value, pretrained);
}

TEST_F(TinyTraining, StopFlagEndsTrainingAfterTheCurrentEpochKeepingTheBestFile) {
  DatasetReader reader(*dataset_);
  std::atomic<bool> stop{false};
  AutoencoderTrainer ae(reader, "lidar", TinyAutoencoderConfig(5));
  const std::string ae_file = (*dir_ / "ae_stopped.h5").string();
  const TrainResult a = ae.Train(
      ae_file, [&](const EpochStats& s) { stop.store(s.epoch == 2); }, &stop);
  EXPECT_TRUE(a.interrupted);
  EXPECT_EQ(a.epochs.size(), 2u);
  EXPECT_TRUE(fs::exists(ae_file));

  stop.store(true);  // set before the first batch: one (empty) epoch, still validated and saved
  EdsTrainer eds(reader, Inputs(true, false, Autoencoder("depth"), ""), TinyEdsConfig(4),
                 TinyAutoencoderConfig(1));
  const std::string eds_file = (*dir_ / "eds_stopped.h5").string();
  const TrainResult e = eds.Train(eds_file, {}, &stop);
  EXPECT_TRUE(e.interrupted);
  ASSERT_EQ(e.epochs.size(), 1u);
  EXPECT_EQ(e.epochs[0].val_loss, e.initial_val_loss);  // no update happened
  EXPECT_NEAR(eds.Evaluate(*EdsModel::Load(eds_file)).loss, e.best_val_loss,
              1e-6 * e.best_val_loss);
}

TEST_F(TinyTraining, MismatchedAutoencoderAndShortSplitsAreRefusedByName) {
  const std::string depth_ae = Autoencoder("depth");
  DatasetReader reader(*dataset_);
  // A depth autoencoder passed as the LiDAR's.
  try {
    EdsTrainer t(reader, Inputs(false, true, "", depth_ae), TinyEdsConfig(1),
                 TinyAutoencoderConfig(1));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(depth_ae), std::string::npos) << e.what();
  }
  // Windows longer than every episode.
  EdsTrainConfig long_windows = TinyEdsConfig(1);
  long_windows.seq_len = 13;
  try {
    EdsTrainer t(reader, Inputs(true, false, depth_ae, ""), long_windows, TinyAutoencoderConfig(1));
    FAIL() << "expected an error";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find(*dataset_), std::string::npos) << e.what();
  }
}

// Stage 2 on noisy depth copies: the validation split is encoded through the camera's noise (so
// the same initial model scores differently than on clean depth), a seed repeats the whole run,
// and the settings it cannot work with are refused by name.
TEST_F(TinyTraining, NoisyDepthCopiesChangeTheValidationInputsAndRepeatWithTheSeed) {
  const std::string depth_ae = Autoencoder("depth"), lidar_ae = Autoencoder("lidar");
  DatasetReader reader(*dataset_);
  EdsTrainInputs inputs = Inputs(true, true, depth_ae, lidar_ae);
  inputs.depth_noise.gaussian_std = 0.05;
  inputs.depth_max_range = 3.0;
  EdsTrainConfig noisy = TinyEdsConfig(2);
  noisy.depth_noise_copies = 2;
  EdsTrainer clean_trainer(reader, inputs, TinyEdsConfig(2), TinyAutoencoderConfig(1));
  EdsTrainer a(reader, inputs, noisy, TinyAutoencoderConfig(1));
  EdsTrainer b(reader, inputs, noisy, TinyAutoencoderConfig(1));
  // The same seed gives the same initial weights; only the validation inputs differ.
  const double clean_loss = clean_trainer.Evaluate(clean_trainer.model()).loss;
  const double noisy_loss = a.Evaluate(a.model()).loss;
  EXPECT_NE(clean_loss, noisy_loss);
  EXPECT_EQ(noisy_loss, b.Evaluate(b.model()).loss);
  const TrainResult ra = a.Train((*dir_ / "eds_noisy_a.h5").string(), {});
  const TrainResult rb = b.Train((*dir_ / "eds_noisy_b.h5").string(), {});
  ASSERT_EQ(ra.epochs.size(), 2u);
  for (size_t i = 0; i < ra.epochs.size(); ++i) {
    EXPECT_EQ(ra.epochs[i].train_loss, rb.epochs[i].train_loss) << "epoch " << i + 1;
    EXPECT_EQ(ra.epochs[i].val_loss, rb.epochs[i].val_loss) << "epoch " << i + 1;
  }

  auto refused = [&](EdsTrainInputs in, EdsTrainConfig config, const std::string& why) {
    try {
      EdsTrainer t(reader, in, config, TinyAutoencoderConfig(1));
      ADD_FAILURE() << "expected an error: " << why;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), "eds.depth_noise_copies") << why << ": " << e.what();
    }
  };
  EdsTrainConfig finetune = noisy;
  finetune.finetune_encoders = true;
  refused(inputs, finetune, "trained encoders");
  refused(Inputs(false, true, "", lidar_ae), noisy, "no depth modality");
  EdsTrainInputs no_range = inputs;
  no_range.depth_max_range = 0.0;
  refused(no_range, noisy, "no max range");
  EdsTrainInputs no_depth_ae = inputs;
  no_depth_ae.depth_autoencoder.clear();
  refused(no_depth_ae, noisy, "a depth encoder from scratch");
}

}  // namespace
}  // namespace hmloco::eds
