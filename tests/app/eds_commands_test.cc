// The EDS training commands: configs/perception/eds_train.yaml loads with the documented
// defaults, unknown keys and bad values fail naming the file (or --set) and the path, and
// pretrain-ae / train-eds run end to end through the CLI on a tiny dataset (metrics.csv rows,
// reconstruction.png, model files that load), refusing a missing dataset by name.
#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "app/config/eds_train_config_loader.h"
#include "perception/dataset/dataset_writer.h"
#include "perception/eds/conv_autoencoder.h"
#include "perception/eds/eds_model.h"
#include "tests/app/read_file.h"
#include "tests/app/tiny_dataset.h"
#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hmloco_eds_cmd_" + name + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string LoadError(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    LoadEdsTrainSettings(path, overrides);
  } catch (const ConfigFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error loading " << path;
  return "";
}

void ExpectContains(const std::string& message, const std::vector<std::string>& parts) {
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' missing in: " << message;
  }
}

int Cli(std::vector<std::string> args) { return RunHmloco(std::move(args)); }

std::vector<std::string> Lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(EdsTrainConfig, DefaultFileLoadsWithTheDocumentedValues) {
  const EdsTrainSettings s = LoadEdsTrainSettings(DefaultEdsTrainConfigPath(), {});
  EXPECT_DOUBLE_EQ(s.autoencoder.corruption.noise_std, 0.01);
  EXPECT_DOUBLE_EQ(s.autoencoder.corruption.occlusion_max_share, 0.03);
  EXPECT_EQ(s.autoencoder.depth.latent_dim, 256);
  EXPECT_EQ(s.autoencoder.depth.conv_channels, (std::vector<int>{16, 32, 32, 32}));
  EXPECT_EQ(s.eds.seq_len, 32);
  EXPECT_EQ(s.eds.reconstructor.gru_hidden, 256);
  EXPECT_EQ(s.eds.reconstructor.gru_layers, 2);
  EXPECT_FALSE(s.eds.finetune_encoders);
  EXPECT_DOUBLE_EQ(s.eds.loss.edge_weight, 0.0);
  const EdsTrainSettings o =
      LoadEdsTrainSettings(DefaultEdsTrainConfigPath(),
                           {"eds.loss.edge_weight=0.02", "autoencoder.lidar.mask_channel=true"});
  EXPECT_DOUBLE_EQ(o.eds.loss.edge_weight, 0.02);
  EXPECT_TRUE(o.autoencoder.lidar_mask_channel);
}

TEST(EdsTrainConfig, UnknownKeysAndBadValuesNameFileAndPath) {
  const fs::path dir = TempDir("config");
  const std::string file = (dir / "bad.yaml").string();
  std::ofstream(file) << "eds:\n  epochs: 2\n  bogus_key: 1\n";
  ExpectContains(LoadError(file), {file, "eds.bogus_key"});
  std::ofstream(file) << "autoencoder:\n  corruption:\n    noise_sdt: 0.02\n";
  ExpectContains(LoadError(file), {file, "autoencoder.corruption.noise_sdt"});
  std::ofstream(file) << "dataset:\n  samples: 5\n";
  ExpectContains(LoadError(file), {file, "dataset"});
  std::ofstream(file) << "eds:\n  loss:\n    edge_weight: -1\n";
  ExpectContains(LoadError(file), {file, "eds.loss.edge_weight", "-1"});
  std::ofstream(file) << "eds:\n  loss:\n    pixel: huber\n";
  ExpectContains(LoadError(file), {file, "eds.loss.pixel", "huber"});
  std::ofstream(file) << "autoencoder:\n  depth:\n    conv_channels: [8, 8, 8]\n";
  ExpectContains(LoadError(file), {file, "autoencoder.depth.conv_channels", "4 entries"});
  ExpectContains(LoadError(DefaultEdsTrainConfigPath(), {"eds.plateau_factor=1.5"}),
                 {"--set", "eds.plateau_factor"});
  ExpectContains(LoadError(DefaultEdsTrainConfigPath(), {"eds.model.gru_hiden=8"}),
                 {"--set", "eds.model.gru_hiden"});
  fs::remove_all(dir);
}

TEST(EdsCommands, PretrainAndTrainEndToEndThroughTheCli) {
  const fs::path dir = TempDir("e2e");
  const std::string dataset = (dir / "tiny.h5").string();
  WriteTinyDataset(dataset);
  const std::vector<std::string> tiny_ae = {"--set", "autoencoder.epochs=2",
                                            "--set", "autoencoder.batch_size=8",
                                            "--set", "autoencoder.threads=1",
                                            "--set", "autoencoder.depth.downsample=2",
                                            "--set", "autoencoder.depth.latent_dim=8",
                                            "--set", "autoencoder.depth.conv_channels=[4,4,4,4]"};
  std::vector<std::string> args = {
      "pretrain-ae", "--modality", "depth", "--dataset", dataset, "--out", (dir / "ae").string()};
  args.insert(args.end(), tiny_ae.begin(), tiny_ae.end());
  ASSERT_EQ(Cli(args), 0);
  const std::vector<std::string> ae_csv = Lines(dir / "ae" / "metrics.csv");
  ASSERT_EQ(ae_csv.size(), 3u);
  EXPECT_EQ(ae_csv[0], "epoch,train_loss,val_loss,lr,seconds");
  EXPECT_EQ(ae_csv[2].rfind("2,", 0), 0u);
  EXPECT_TRUE(fs::exists(dir / "ae" / "reconstruction.png"));
  EXPECT_TRUE(fs::exists(dir / "ae" / "config.yaml"));
  const std::string ae_file = (dir / "ae" / "autoencoder_depth.h5").string();
  EXPECT_EQ(eds::LoadAutoencoder(ae_file)->config().latent_dim, 8);

  args = {"train-eds",
          "--dataset",
          dataset,
          "--modalities",
          "depth",
          "--depth-ae",
          ae_file,
          "--seq-len",
          "5",
          "--out",
          (dir / "eds").string(),
          "--set",
          "eds.epochs=2",
          "--set",
          "eds.threads=1",
          "--set",
          "eds.batch_size=4",
          "--set",
          "eds.model.fusion_dim=16",
          "--set",
          "eds.model.gru_hidden=16",
          "--set",
          "eds.model.head_hidden=16"};
  ASSERT_EQ(Cli(args), 0);
  const std::vector<std::string> eds_csv = Lines(dir / "eds" / "metrics.csv");
  ASSERT_EQ(eds_csv.size(), 3u);
  EXPECT_EQ(eds_csv[0], "epoch,train_loss,val_loss,lr,seconds,val_mae_cm,val_rmse_cm");
  std::unique_ptr<eds::EdsModel> model =
      eds::EdsModel::Load((dir / "eds" / "eds_model.h5").string());
  EXPECT_TRUE(model->config().use_depth);
  EXPECT_FALSE(model->config().use_lidar);
  EXPECT_EQ(model->config().reconstructor.gru_hidden, 16);
  EXPECT_EQ(model->config().grid.nx, 5);

  // Errors: rc 1 with the reason on the log, and no run directory.
  auto ring = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(16);
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("test", ring));
  const std::string missing = (dir / "missing.h5").string();
  EXPECT_EQ(Cli({"train-eds", "--dataset", missing, "--out", (dir / "x").string()}), 1);
  EXPECT_EQ(Cli({"pretrain-ae", "--modality", "lidar", "--dataset", missing, "--out",
                 (dir / "y").string()}),
            1);
  EXPECT_EQ(Cli({"train-eds", "--dataset", dataset, "--modalities", "depth,sonar", "--out",
                 (dir / "z").string()}),
            1);
  // A setting that does not fit the dataset (12 x 16 depth): a config error (rc 2).
  EXPECT_EQ(Cli({"pretrain-ae", "--modality", "depth", "--dataset", dataset, "--out",
                 (dir / "w").string(), "--set", "autoencoder.depth.downsample=5"}),
            2);
  const std::vector<std::string> log = ring->last_formatted();
  ASSERT_EQ(log.size(), 4u);
  ExpectContains(log[0], {missing, "no such dataset file"});
  ExpectContains(log[1], {missing, "no such dataset file"});
  ExpectContains(log[2], {"--modalities", "sonar"});
  ExpectContains(
      log[3], {"--set autoencoder.depth.downsample=5", "autoencoder.depth.downsample", "12 x 16"});
  for (const char* d : {"x", "y", "z", "w"}) EXPECT_FALSE(fs::exists(dir / d)) << d;

  // A second run into a directory that holds the first one's result is refused before it
  // writes: a run that saved nothing must not present the earlier model as its own.
  const std::string ae_before = ReadAll(ae_file);
  const std::string config_before = ReadAll(dir / "ae" / "config.yaml");
  args = {"pretrain-ae", "--modality", "depth", "--dataset", dataset, "--out", (dir / "ae").string()};
  args.insert(args.end(), tiny_ae.begin(), tiny_ae.end());
  EXPECT_EQ(Cli(args), 1);
  ExpectContains(ring->last_formatted().back(),
                 {(dir / "ae").string(), "holds autoencoder_depth.h5 from an earlier run"});
  EXPECT_EQ(ReadAll(ae_file), ae_before);
  EXPECT_EQ(ReadAll(dir / "ae" / "config.yaml"), config_before);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmloco::app
