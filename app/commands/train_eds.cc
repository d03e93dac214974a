// hmloco train-eds: stage 2 of the EDS, the recurrent heightmap reconstructor trained with BPTT
// on sequences of a perception dataset (perception/eds/training/eds_trainer.h), on the encoders
// of pretrain-ae (--depth-ae / --lidar-ae; frozen unless eds.finetune_encoders). A used modality
// without an autoencoder file starts from random weights with a warning and is trained with the
// reconstructor (frozen random encoders would be pointless). Settings: the `eds:` section of
// configs/perception/eds_train.yaml (and `autoencoder.depth` / `.lidar` for the architecture of
// an encoder trained from scratch). The run directory gets config.yaml, log.txt, metrics.csv
// (epoch, train_loss, val_loss, lr, seconds, val_mae_cm, val_rmse_cm) and the best model by
// validation loss, eds_model.h5 (EdsModel::Save: grid, modalities and normalization included).
// Ctrl-C ends training after the current batch; that partial epoch is validated and logged.
// Under mpirun / srun it is one rank of a data-parallel job (eds_trainer.h): eds.batch_size is
// the job's, rank 0 alone writes the run directory.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>

#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/format.h"
#include "app/interrupt.h"
#include "app/job.h"
#include "app/config/eds_train_config_loader.h"
#include "app/config/perception_config_loader.h"
#include "app/run_directory.h"
#include "perception/dataset/dataset_reader.h"
#include "perception/eds/eds_model.h"
#include "perception/eds/training/eds_trainer.h"
#include "perception/eds/training/train_clock.h"
#include "rl/distributed.h"

namespace hmloco::app {
namespace {

struct TrainEdsOptions {
  ConfigOptions config;
  std::string dataset;
  std::string modalities = "depth,lidar";
  int seq_len = 0;  // 0: eds.seq_len
  std::string depth_ae, lidar_ae;
  std::string out;
};

eds::EdsTrainInputs ParseInputs(const TrainEdsOptions& o) {
  eds::EdsTrainInputs in;
  std::set<std::string> names;
  std::stringstream ss(o.modalities);
  for (std::string name; std::getline(ss, name, ',');) {
    if (name != "depth" && name != "lidar") {
      throw std::runtime_error("--modalities: unknown modality '" + name +
                               "' (expected depth,lidar | depth | lidar)");
    }
    names.insert(name);
  }
  if (names.empty()) throw std::runtime_error("--modalities: at least one of depth and lidar");
  in.use_depth = names.count("depth") > 0;
  in.use_lidar = names.count("lidar") > 0;
  for (const std::string& f : {o.depth_ae, o.lidar_ae}) {
    if (!f.empty() && !std::filesystem::exists(f)) {
      throw std::runtime_error(f +
                               ": no such autoencoder file (write one with hmloco pretrain-ae)");
    }
  }
  if (in.use_depth) in.depth_autoencoder = o.depth_ae;
  if (in.use_lidar) in.lidar_autoencoder = o.lidar_ae;
  if (!in.use_depth && !o.depth_ae.empty()) spdlog::warn("--depth-ae ignored: depth is not used");
  if (!in.use_lidar && !o.lidar_ae.empty()) spdlog::warn("--lidar-ae ignored: lidar is not used");
  return in;
}

void RunTrainEds(const TrainEdsOptions& o) {
  EdsTrainSettings settings = LoadEdsTrainSettings(o.config.config, o.config.overrides);
  if (o.seq_len > 0) settings.eds.seq_len = o.seq_len;
  if (!std::filesystem::exists(o.dataset)) {
    throw std::runtime_error(o.dataset + ": no such dataset file (record one with hmloco dataset)");
  }
  eds::EdsTrainInputs inputs = ParseInputs(o);
  Communicator& comm = Job();
  rl::RequireSameOnEveryRank(
      comm, rl::Fingerprint(settings.doc.Dump() + "\n" + o.dataset + "\n" + o.modalities + "\n" +
                            o.depth_ae + "\n" + o.lidar_ae + "\n" + o.out),
      "configuration (resolved settings, --dataset, --modalities, --depth-ae, --lidar-ae, --out)");
  DatasetReader reader(o.dataset);
  if (!reader.InterruptionNote().empty()) spdlog::warn("{}", reader.InterruptionNote());
  if (settings.eds.depth_noise_copies > 0) {
    // The noise of the camera that recorded the frames, as the dataset describes it.
    const SensorsConfig sensors = ReadDatasetSensors(reader.info().sensors_config, o.dataset);
    inputs.depth_noise = sensors.depth_noise;
    inputs.depth_max_range = sensors.depth.max_range;
    spdlog::info("depth: {} noisy copies per train frame (stereo {}, baseline {} m, subpixel {}, "
                 "Gaussian {} m, edge dropout {}, occlusion <= {})",
                 settings.eds.depth_noise_copies, sensors.depth_noise.stereo,
                 sensors.depth_noise.stereo_baseline, sensors.depth_noise.stereo_subpixel,
                 sensors.depth_noise.gaussian_std, sensors.depth_noise.edge_dropout_prob,
                 sensors.depth_noise.occlusion_max_share);
  }
  std::string name = "eds";
  if (inputs.use_depth) name += "-depth";
  if (inputs.use_lidar) name += "-lidar";
  // The trainer (which checks the settings and files against the dataset) before the run
  // directory, so a bad setting leaves no directory behind.
  std::unique_ptr<eds::EdsTrainer> trainer;
  try {
    trainer = std::make_unique<eds::EdsTrainer>(reader, inputs, settings.eds, settings.autoencoder);
  } catch (const ConfigError& e) {
    RethrowWithFile(settings.doc, e);
  }
  if (settings.eds.optim.batch_size % comm.size() != 0) {
    RethrowWithFile(settings.doc,
                    ConfigError("eds.batch_size",
                                std::to_string(settings.eds.optim.batch_size) +
                                    " sequences do not split evenly over " +
                                    std::to_string(comm.size()) + " ranks: give a multiple of "
                                    "the rank count"));
  }
  // Rank 0 owns the run directory; the others train beside it.
  std::optional<RunDirectory> run_dir;
  if (comm.is_root()) {
    run_dir.emplace(
        RunDirectory::Create(name, settings.doc, o.out, {"eds_model.h5", "metrics.csv"}));
  }
  comm.Barrier();
  spdlog::info("train-eds: {} ({} frames, {} episodes), modalities {}, seq_len {}", o.dataset,
               reader.info().num_frames, reader.info().num_episodes, o.modalities,
               settings.eds.seq_len);
  for (const std::string& w : trainer->warnings()) spdlog::warn("{}", w);
  eds::EdsModel& model = trainer->model();
  const eds::EdsConfig& cfg = model.config();
  int64_t num_params = 0;
  for (const nn::Param& p : model.Parameters()) num_params += p.value->size();
  spdlog::info(
      "encoders {}; {} trainable parameters; grid {} x {}; height offset {:.3f} m, "
      "scale {:.3f} m; {} train frames, {} validation windows",
      trainer->encoders_trainable() ? "trained" : "frozen (latents cached)", num_params,
      cfg.grid.nx, cfg.grid.ny, cfg.height_offset, cfg.height_scale, trainer->num_train_frames(),
      trainer->num_val_windows());
  const eds::EdsTrainConfig& c = settings.eds;
  spdlog::info("AdamW lr {} wd {}, batch {} sequences, {} epochs, pixel loss {}, edge_weight {}",
               c.optim.lr, c.optim.weight_decay, c.optim.batch_size, c.optim.epochs, c.loss.pixel,
               c.loss.edge_weight);
  if (comm.distributed()) {
    spdlog::info("data-parallel: {}, {} sequences per rank and batch", comm.Describe(),
                 c.optim.batch_size / comm.size());
  }
  const std::string best_file = run_dir ? run_dir->File("eds_model.h5") : std::string();
  std::optional<eds::EpochCsv> csv;
  if (run_dir) csv.emplace(run_dir->File("metrics.csv"), true);
  auto on_epoch = [&](const eds::EpochStats& s) {
    if (csv) csv->Write(s);
    spdlog::info(
        "epoch {}/{}  train {:.3e}  val {:.3e}{}  MAE {:.2f} cm  RMSE {:.2f} cm  "
        "lr {:.2e}  {:.1f} s  ETA {}",
        s.epoch, s.epochs, s.train_loss, s.val_loss, s.best ? " *" : "  ", 100 * s.val_mae,
        100 * s.val_rmse, s.lr, s.seconds, FormatDuration(s.eta));
  };
  // Ctrl-C ends training after the current batch; that epoch is validated, the best file kept.
  InterruptScope interrupt;
  const eds::TrainResult result =
      trainer->Train(best_file, on_epoch, &interrupt.flag(), &comm);
  if (!comm.is_root()) return;
  if (result.interrupted) {
    spdlog::warn("interrupted after epoch {} of {}: the best model so far is kept",
                 result.epochs.size(), settings.eds.optim.epochs);
  }
  if (!std::filesystem::exists(best_file)) {
    throw std::runtime_error(best_file + ": not written: no epoch reached a finite validation "
                             "loss (before training: " + std::to_string(result.initial_val_loss) +
                             "); check the dataset and eds.optim.lr");
  }
  // The file alone must reproduce the best epoch's validation figures.
  std::unique_ptr<eds::EdsModel> best = eds::EdsModel::Load(best_file);
  const eds::EdsValMetrics val = trainer->Evaluate(*best);
  spdlog::info(
      "validation loss {:.3e} before training, best {:.3e} (epoch {}); reloaded {}: "
      "MAE {:.2f} cm, RMSE {:.2f} cm",
      result.initial_val_loss, result.best_val_loss, result.best_epoch, best_file, 100 * val.mae,
      100 * val.rmse);
}

}  // namespace

void AddTrainEdsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "train-eds", "EDS stage 2: train the recurrent heightmap reconstructor on a dataset");
  auto o = std::make_shared<TrainEdsOptions>();
  AddConfigOptions(cmd, &o->config, DefaultEdsTrainConfigPath());
  cmd->add_option("--dataset", o->dataset, "perception dataset (.h5, hmloco dataset)")->required();
  cmd->add_option("--modalities", o->modalities, "depth,lidar | depth | lidar")
      ->capture_default_str();
  cmd->add_option("--seq-len", o->seq_len, "BPTT window in frames (default: eds.seq_len)")
      ->check(InRange(1, 100000));
  cmd->add_option("--depth-ae", o->depth_ae, "depth autoencoder of pretrain-ae (.h5)");
  cmd->add_option("--lidar-ae", o->lidar_ae, "LiDAR autoencoder of pretrain-ae (.h5)");
  cmd->add_option("--out", o->out, "run directory (default runs/eds-<modalities>-<time>)");
  cmd->callback([o]() { RunTrainEds(*o); });
}

}  // namespace hmloco::app
