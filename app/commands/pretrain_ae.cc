// hmloco pretrain-ae: stage 1 of the EDS, one modality's convolutional autoencoder trained on
// corrupted frames of a perception dataset (perception/eds/training/autoencoder_trainer.h).
// Settings: the `autoencoder:` section of configs/perception/eds_train.yaml. The run directory
// gets config.yaml, log.txt, metrics.csv (epoch, train_loss, val_loss, lr, seconds), the best
// autoencoder by validation loss (autoencoder_<modality>.h5, the input of train-eds --depth-ae /
// --lidar-ae) and reconstruction.png (clean | corrupted input | reconstruction | |error| for a
// few validation frames, drawn from the best model).
// Ctrl-C ends training after the current batch; that partial epoch is validated and logged.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>

#include "app/commands/command.h"
#include "app/format.h"
#include "app/interrupt.h"
#include "app/config/eds_train_config_loader.h"
#include "app/plot/image_grid.h"
#include "app/run_directory.h"
#include "perception/dataset/dataset_reader.h"
#include "perception/eds/conv_autoencoder.h"
#include "perception/eds/training/autoencoder_trainer.h"
#include "perception/eds/training/train_clock.h"

namespace hmloco::app {
namespace {

struct PretrainAeOptions {
  ConfigOptions config;
  std::string modality;
  std::string dataset;
  std::string out;
};

void WriteReconstructionPng(const std::vector<eds::AutoencoderPreview>& previews,
                            const eds::ModalityConfig& m, const std::string& file) {
  std::vector<plot::ImageTile> tiles;
  plot::ImageGridOptions options;
  options.title = m.name + " autoencoder, validation frames (m)";
  options.columns = 4;
  for (const eds::AutoencoderPreview& p : previews) {
    // One colour scale per row (the clean frame's range), so input and output compare.
    const double vmax = std::max(1e-3f, p.clean.maxCoeff());
    auto tile = [&](const std::string& title, const Eigen::MatrixXf& image, double lo, double hi) {
      plot::ImageTile t;
      t.title = title;
      t.image = image;
      t.vmin = lo;
      t.vmax = hi;
      return t;
    };
    tiles.push_back(tile("clean", p.clean, 0.0, vmax));
    tiles.push_back(tile("corrupted input", p.input, 0.0, vmax));
    tiles.push_back(tile("reconstruction", p.reconstruction, 0.0, vmax));
    plot::ImageTile error = tile("|error|", (p.reconstruction - p.clean).cwiseAbs(), 0.0,
                                 std::numeric_limits<double>::quiet_NaN());
    error.colormap = &plot::Colormap::Gray();
    tiles.push_back(error);
    options.row_labels.push_back("frame " + std::to_string(p.frame));
  }
  plot::RenderImageGrid(tiles, options).SavePng(file);
}

void RunPretrainAe(const PretrainAeOptions& o) {
  EdsTrainSettings settings = LoadEdsTrainSettings(o.config.config, o.config.overrides);
  if (!std::filesystem::exists(o.dataset)) {
    throw std::runtime_error(o.dataset + ": no such dataset file (record one with hmloco dataset)");
  }
  DatasetReader reader(o.dataset);
  if (!reader.InterruptionNote().empty()) spdlog::warn("{}", reader.InterruptionNote());
  // The trainer (which checks the settings against the dataset) before the run directory, so a
  // bad setting leaves no directory behind.
  std::unique_ptr<eds::AutoencoderTrainer> trainer;
  try {
    trainer = std::make_unique<eds::AutoencoderTrainer>(reader, o.modality, settings.autoencoder);
  } catch (const ConfigError& e) {
    RethrowWithFile(settings.doc, e);
  }
  RunDirectory run = RunDirectory::Create("ae-" + o.modality, settings.doc, o.out,
                                          {"autoencoder_" + o.modality + ".h5", "metrics.csv"});
  const eds::ModalityConfig& m = trainer->modality();
  const eds::AutoencoderTrainConfig& c = settings.autoencoder;
  int64_t num_params = 0;
  for (const nn::Param& p : trainer->autoencoder().Parameters()) num_params += p.value->size();
  spdlog::info("pretrain-ae {}: {} ({} frames, {} episodes)", o.modality, o.dataset,
               reader.info().num_frames, reader.info().num_episodes);
  spdlog::info(
      "input {}x{}x{} (raw {}x{}, downsample {}), conv {}-{}-{}-{}, latent {}, {} "
      "parameters; {} train frames ({} episodes), {} validation frames",
      m.raw_channels, m.height(), m.width(), m.raw_height, m.raw_width, m.downsample,
      m.conv_channels[0], m.conv_channels[1], m.conv_channels[2], m.conv_channels[3], m.latent_dim,
      num_params, trainer->num_train_frames(), trainer->num_train_episodes(),
      trainer->num_val_frames());
  spdlog::info(
      "corruption: noise {} m, occlusion up to {:.1f} % in up to {} rectangles; "
      "AdamW lr {} wd {}, batch {}, {} epochs",
      c.corruption.noise_std, 100 * c.corruption.occlusion_max_share,
      c.corruption.occlusion_max_rects, c.optim.lr, c.optim.weight_decay, c.optim.batch_size,
      c.optim.epochs);
  const std::string best_file = run.File("autoencoder_" + o.modality + ".h5");
  eds::EpochCsv csv(run.File("metrics.csv"), false);
  // Ctrl-C ends training after the current batch; that epoch is validated, the best file kept.
  InterruptScope interrupt;
  const eds::TrainResult result = trainer->Train(
      best_file,
      [&](const eds::EpochStats& s) {
        csv.Write(s);
        spdlog::info("epoch {}/{}  train {:.5f}  val {:.5f}{}  lr {:.2e}  {:.1f} s  ETA {}",
                     s.epoch, s.epochs, s.train_loss, s.val_loss, s.best ? " *" : "  ", s.lr,
                     s.seconds, FormatDuration(s.eta));
      },
      &interrupt.flag());
  if (result.interrupted) {
    spdlog::warn("interrupted after epoch {} of {}: the best model so far is kept",
                 result.epochs.size(), settings.autoencoder.optim.epochs);
  }
  if (!std::filesystem::exists(best_file)) {
    throw std::runtime_error(best_file + ": not written: no epoch reached a finite validation "
                             "loss (before training: " + std::to_string(result.initial_val_loss) +
                             "); check the dataset and autoencoder.optim.lr");
  }
  spdlog::info("validation loss {:.5f} before training, best {:.5f} (epoch {}): {}",
               result.initial_val_loss, result.best_val_loss, result.best_epoch, best_file);
  if (c.preview_frames > 0) {
    std::unique_ptr<eds::ConvAutoencoder> best = eds::LoadAutoencoder(best_file);
    const std::string png = run.File("reconstruction.png");
    WriteReconstructionPng(trainer->Preview(*best, c.preview_frames), m, png);
    spdlog::info("reconstructions: {}", png);
  }
}

}  // namespace

void AddPretrainAeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("pretrain-ae",
                                 "EDS stage 1: pretrain a depth or LiDAR autoencoder on a dataset");
  auto o = std::make_shared<PretrainAeOptions>();
  AddConfigOptions(cmd, &o->config, DefaultEdsTrainConfigPath());
  cmd->add_option("--modality", o->modality, "depth | lidar")
      ->required()
      ->check(CLI::IsMember({"depth", "lidar"}));
  cmd->add_option("--dataset", o->dataset, "perception dataset (.h5, hmloco dataset)")->required();
  cmd->add_option("--out", o->out, "run directory (default runs/ae-<modality>-<time>)");
  cmd->callback([o]() { RunPretrainAe(*o); });
}

}  // namespace hmloco::app
