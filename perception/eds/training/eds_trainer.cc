#include "perception/eds/training/eds_trainer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "envs/config_error.h"
#include "envs/terrain/uniform_rng.h"
#include "perception/dataset/state_features.h"
#include "perception/eds/conv_autoencoder.h"
#include "perception/eds/image_preprocess.h"
#include "perception/eds/modality_images.h"
#include "perception/eds/training/autoencoder_trainer.h"
#include "perception/eds/training/edge_loss.h"
#include "perception/eds/training/train_clock.h"
#include "perception/sensor_noise.h"
#include "policy/nn/adam.h"
#include "policy/nn/grad_clip.h"
#include "policy/nn/lr_schedule.h"

namespace hmloco::eds {
namespace {

PixelLoss PixelLossOf(const EdsLossConfig& loss) {
  return loss.pixel == "l1" ? PixelLoss::kL1 : PixelLoss::kMse;
}

// The modality of an autoencoder file, checked against the dataset's image size.
ModalityConfig CheckedModality(const ConvAutoencoder& ae, const std::string& name,
                               const std::string& file, const DatasetLayout& layout) {
  const ModalityConfig& m = ae.config();
  const ImageChannel& image = ModalityImage(layout, name);
  const int rows = image.rows, cols = image.cols;
  if (m.name != name) {
    throw std::runtime_error(file + ": is a " + m.name + " autoencoder, expected " + name);
  }
  if (m.raw_height != rows || m.raw_width != cols) {
    throw std::runtime_error(file + ": autoencoder input is " + std::to_string(m.raw_height) +
                             " x " + std::to_string(m.raw_width) + ", the dataset's " + name +
                             " images are " + std::to_string(rows) + " x " + std::to_string(cols));
  }
  return m;
}

}  // namespace

EdsTrainer::EdsTrainer(DatasetReader& reader, const EdsTrainInputs& inputs,
                       const EdsTrainConfig& config, const AutoencoderTrainConfig& architecture)
    : reader_(reader), config_(config), inputs_(inputs) {
  config_.Validate("eds");
  if (!inputs.use_depth && !inputs.use_lidar) {
    throw ConfigError("eds.modalities", "at least one of depth and lidar must be used");
  }
  // Validation windows: non-overlapping, from each episode's start.
  for (int e : reader.Episodes(DatasetSplit::kVal)) {
    for (int s = 0; s + config_.seq_len <= reader.EpisodeLength(e); s += config_.seq_len) {
      val_windows_.push_back({e, s});
    }
  }
  if (val_windows_.empty()) {
    throw DatasetError(reader.path() + ": no validation episode has seq_len = " +
                       std::to_string(config_.seq_len) + " frames");
  }
  SequenceSampler check(reader, DatasetSplit::kTrain, config_.seq_len, 0);  // throws if none
  const DatasetLayout& layout = reader.info().layout;
  EdsConfig cfg;
  cfg.use_depth = inputs.use_depth;
  cfg.use_lidar = inputs.use_lidar;
  std::vector<std::unique_ptr<ConvAutoencoder>> loaded;
  bool all_pretrained = true;
  auto modality = [&](bool used, const std::string& name, const std::string& file,
                      ModalityConfig* out) {
    if (!used) return;
    if (file.empty()) {
      *out = AutoencoderModality(architecture, name, layout);
      all_pretrained = false;
      warnings_.push_back("no " + name + " autoencoder given: the " + name +
                          " encoder starts from random weights and is trained with the "
                          "reconstructor");
      return;
    }
    loaded.push_back(LoadAutoencoder(file));
    *out = CheckedModality(*loaded.back(), name, file, layout);
  };
  modality(cfg.use_depth, "depth", inputs.depth_autoencoder, &cfg.depth);
  modality(cfg.use_lidar, "lidar", inputs.lidar_autoencoder, &cfg.lidar);
  trainable_ = config_.finetune_encoders || !all_pretrained;
  const int noisy_copies = config_.depth_noise_copies;
  if (noisy_copies > 0) {
    if (!cfg.use_depth || trainable_) {
      throw ConfigError("eds.depth_noise_copies",
                        !cfg.use_depth ? "needs the depth modality"
                                       : "needs frozen, pretrained encoders (a --depth-ae and "
                                         "finetune_encoders: false)");
    }
    if (!(inputs.depth_max_range > 0.0)) {
      throw ConfigError("eds.depth_noise_copies", "needs the camera's depth max_range (> 0)");
    }
    ValidateDepthNoiseConfig(inputs.depth_noise);
  }

  // Frozen encoders: the autoencoders' own encoders give the cached latents (the model loads
  // the same weights below, so its Encode would give the same values).
  std::vector<ConvEncoder*> encoders;
  if (!trainable_) {
    for (auto& ae : loaded) encoders.push_back(&ae->encoder());
  }
  // Separate noise streams for the two splits (the validation copy is not a train copy).
  const uint64_t noise_seed = MixSeed(config_.optim.seed, 0x6470746e6f697365ULL);  // "dptnoise"
  ReadSplit(DatasetSplit::kTrain, encoders, noisy_copies, noise_seed, &train_);
  ReadSplit(DatasetSplit::kVal, encoders, noisy_copies > 0 ? 1 : 0, ~noise_seed, &val_);

  // Normalization from the train split.
  cfg.state_dim = kDatasetStateDim;
  cfg.state_mean.resize(cfg.state_dim);
  cfg.state_std.resize(cfg.state_dim);
  const double n = static_cast<double>(train_.frames);
  for (int i = 0; i < cfg.state_dim; ++i) {
    const Eigen::VectorXd row = train_.state.row(i).transpose().cast<double>();
    const double mean = row.mean();
    cfg.state_mean[i] = mean;
    cfg.state_std[i] = std::max(kMinStateStd, std::sqrt((row.array() - mean).square().sum() / n));
  }
  const Eigen::ArrayXXd h = train_.heightmap.cast<double>().array();
  cfg.height_offset = h.mean();
  cfg.height_scale = std::max(1e-3, std::sqrt((h - cfg.height_offset).square().mean()));
  cfg.grid.nx = layout.grid.nx;
  cfg.grid.ny = layout.grid.ny;
  cfg.reconstructor = config_.reconstructor;
  model_ = std::make_unique<EdsModel>(cfg, config_.optim.seed);
  if (cfg.use_depth && !inputs.depth_autoencoder.empty()) {
    model_->LoadEncoderFromAutoencoder(inputs.depth_autoencoder);
  }
  if (cfg.use_lidar && !inputs.lidar_autoencoder.empty()) {
    model_->LoadEncoderFromAutoencoder(inputs.lidar_autoencoder);
  }
  model_->set_encoders_trainable(trainable_);
}

void EdsTrainer::ReadSplit(DatasetSplit split, const std::vector<ConvEncoder*>& encoders,
                           int noisy_copies, uint64_t noise_seed, SplitCache* out) {
  const std::vector<int>& episodes = reader_.Episodes(split);
  const DatasetLayout& layout = reader_.info().layout;
  out->offset.assign(reader_.info().num_episodes, -1);
  out->frames = 0;
  for (int e : episodes) {
    out->offset[e] = out->frames;
    out->frames += reader_.EpisodeLength(e);
  }
  if (out->frames == 0) {
    throw DatasetError(reader_.path() + ": the " + DatasetSplitName(split) +
                       " split has no frames");
  }
  int latent_total = 0;
  for (ConvEncoder* enc : encoders) latent_total += enc->latent_dim();
  out->copies = std::max(1, noisy_copies);
  out->state.resize(kDatasetStateDim, out->frames);
  out->heightmap.resize(layout.grid_size(), out->frames);
  out->latents.resize(latent_total, encoders.empty() ? 0 : out->copies * out->frames);
  std::unique_ptr<DepthNoiseModel> noise;
  if (noisy_copies > 0) {
    const ImageChannel& depth = layout.Image(kDepthImage);
    noise = std::make_unique<DepthNoiseModel>(inputs_.depth_noise, depth.rows, depth.cols,
                                              inputs_.depth_max_range);
  }
  nn::Matrix raw, noisy, net;
  for (int e : episodes) {
    const int len = reader_.EpisodeLength(e);
    reader_.ReadSequence(e, 0, len, &read_);
    const int64_t col = out->offset[e];
    out->state.middleCols(col, len) = read_.state;
    out->heightmap.middleCols(col, len) = read_.heightmap;
    int row = 0;
    for (ConvEncoder* enc : encoders) {
      RawFrames(enc->config(), read_, &raw);
      const bool noisy_depth = noise && enc->config().name == "depth";
      for (int k = 0; k < out->copies; ++k) {
        const int64_t dst = static_cast<int64_t>(k) * out->frames + col;
        if (k > 0 && !noisy_depth) {  // the same clean encoding in every copy
          out->latents.block(row, dst, enc->latent_dim(), len) =
              out->latents.block(row, col, enc->latent_dim(), len);
          continue;
        }
        const nn::Matrix* frames = &raw;
        if (noisy_depth) {
          Rng rng(MixSeed(MixSeed(noise_seed, static_cast<uint64_t>(e)), k));
          noisy = raw;  // (rows * cols x len), each column a row-major image
          for (int t = 0; t < len; ++t) noise->ApplyRowMajor(rng, noisy.col(t).data());
          frames = &noisy;
        }
        for (int c0 = 0; c0 < len; c0 += config_.encode_chunk) {
          const int cols = std::min(config_.encode_chunk, len - c0);
          PreprocessImages(enc->config(), frames->middleCols(c0, cols), &net);
          out->latents.block(row, dst + c0, enc->latent_dim(), cols) = enc->Forward(net);
        }
      }
      row += enc->latent_dim();
    }
  }
}

void EdsTrainer::Gather(EdsModel& model, const SplitCache& cache,
                        const std::vector<SequenceWindow>& windows, Rng* copy_rng) {
  const int b_count = static_cast<int>(windows.size()), t_count = config_.seq_len;
  const Eigen::Index cols = static_cast<Eigen::Index>(b_count) * t_count;
  const EdsConfig& cfg = model.config();
  state_.resize(cache.state.rows(), cols);
  target_.resize(cache.heightmap.rows(), cols);
  if (!trainable_) latents_.resize(cache.latents.rows(), cols);
  if (trainable_ && cfg.use_depth) depth_raw_.resize(cfg.depth.raw_dim(), cols);
  if (trainable_ && cfg.use_lidar) lidar_raw_.resize(cfg.lidar.raw_dim(), cols);
  for (int b = 0; b < b_count; ++b) {
    const SequenceWindow& w = windows[b];
    const int64_t first = cache.offset.at(w.episode) + w.start_frame;
    const int copy = copy_rng && cache.copies > 1 ? copy_rng->UniformInt(cache.copies) : 0;
    const int64_t first_latent = static_cast<int64_t>(copy) * cache.frames + first;
    if (trainable_) reader_.ReadSequence(w.episode, w.start_frame, t_count, &read_);
    for (int t = 0; t < t_count; ++t) {
      const Eigen::Index c = static_cast<Eigen::Index>(t) * b_count + b;
      state_.col(c) = cache.state.col(first + t);
      target_.col(c) = cache.heightmap.col(first + t);
      if (!trainable_) latents_.col(c) = cache.latents.col(first_latent + t);
    }
    if (!trainable_) continue;
    auto scatter = [&](const ModalityConfig& m, nn::Matrix* dst) {
      RawFrames(m, read_, &frame_raw_);
      for (int t = 0; t < t_count; ++t) {
        dst->col(static_cast<Eigen::Index>(t) * b_count + b) = frame_raw_.col(t);
      }
    };
    if (cfg.use_depth) scatter(cfg.depth, &depth_raw_);
    if (cfg.use_lidar) scatter(cfg.lidar, &lidar_raw_);
  }
  if (trainable_) {
    latents_ =
        model.Encode(cfg.use_depth ? &depth_raw_ : nullptr, cfg.use_lidar ? &lidar_raw_ : nullptr);
  }
}

EdsValMetrics EdsTrainer::Evaluate(EdsModel& model) {
  const EdsConfig& cfg = model.config();
  const int b = config_.optim.batch_size;
  EdsValMetrics m;
  double abs_sum = 0.0;
  std::vector<SequenceWindow> batch;
  for (size_t i0 = 0; i0 < val_windows_.size(); i0 += b) {
    batch.assign(val_windows_.begin() + i0,
                 val_windows_.begin() + std::min(val_windows_.size(), i0 + b));
    Gather(model, val_, batch);
    const int bc = static_cast<int>(batch.size());
    h0_.setZero(model.state_dim(), bc);
    prev0_.setZero(cfg.num_points(), bc);
    const nn::Matrix& pred = model.ForwardSequence(latents_, state_, config_.seq_len, h0_, prev0_);
    const HeightmapLossValue v = HeightmapLoss<nn::Scalar>(pred, target_, cfg.grid.nx, cfg.grid.ny,
                                                           config_.loss.edge_weight, nullptr,
                                                           PixelLossOf(config_.loss));
    const double cols = static_cast<double>(pred.cols());
    m.loss += v.total * cols;
    m.mse += v.mse * cols;
    abs_sum += (pred - target_).cwiseAbs().cast<double>().sum();
    m.frames += pred.cols();
  }
  m.loss /= static_cast<double>(m.frames);
  m.mse /= static_cast<double>(m.frames);
  m.mae = abs_sum / (static_cast<double>(m.frames) * cfg.num_points());
  m.rmse = std::sqrt(m.mse);
  return m;
}

TrainResult EdsTrainer::Train(const std::string& best_file, const EpochCallback& on_epoch,
                              const std::atomic<bool>* stop, Communicator* comm_or_null) {
  const OptimConfig& o = config_.optim;
  Communicator& comm = comm_or_null ? *comm_or_null : SingleProcessCommunicator();
  if (o.batch_size % comm.size() != 0) {
    throw ConfigError("eds.batch_size", std::to_string(o.batch_size) +
                                            " sequences do not split evenly over " +
                                            std::to_string(comm.size()) +
                                            " ranks: give a multiple of the rank count");
  }
  OmpThreads threads(o.threads);
  EdsModel& model = *model_;
  const EdsConfig& cfg = model.config();
  std::vector<nn::Param> params = model.Parameters();
  BroadcastParameterValues(comm, params);
  std::vector<float> grad_scratch;
  nn::AdamW optimizer(params, {.lr = o.lr, .weight_decay = o.weight_decay});
  nn::ReduceLrOnPlateau plateau(
      o.lr, {.factor = o.plateau_factor, .patience = o.plateau_patience, .min_lr = o.min_lr});
  // Rank 0 draws what one process would; the other ranks their own streams.
  const uint64_t sampler_seed = o.seed + 0x9E3779B97F4A7C15ULL * static_cast<uint64_t>(comm.rank());
  SequenceSampler sampler(reader_, DatasetSplit::kTrain, config_.seq_len, sampler_seed);
  Rng copy_rng(MixSeed(sampler_seed, 0x636f7079ULL));  // "copy": which noisy copy a window reads
  const int64_t samples = config_.samples_per_epoch > 0 ? config_.samples_per_epoch : train_.frames;
  const int64_t windows_per_epoch = std::max<int64_t>(1, samples / config_.seq_len);

  TrainResult result;
  result.initial_val_loss = Evaluate(model).loss;
  std::vector<SequenceWindow> batch;
  TrainClock clock;
  for (int epoch = 1; epoch <= o.epochs; ++epoch) {
    clock.StartEpoch();
    EpochStats stats{.epoch = epoch, .epochs = o.epochs, .lr = optimizer.learning_rate()};
    double loss_sum = 0.0;
    int64_t loss_cols = 0;
    for (int64_t w0 = 0; w0 < windows_per_epoch; w0 += o.batch_size) {
      if (!comm.AllTrue(stop == nullptr || !stop->load())) {
        result.interrupted = true;
        break;
      }
      // This rank's share of the job's batch (the last, partial batch too: equal on every rank).
      const int bc =
          static_cast<int>(std::min<int64_t>(o.batch_size, windows_per_epoch - w0) / comm.size());
      if (bc == 0) break;
      batch.resize(bc);
      for (SequenceWindow& w : batch) w = sampler.Next();
      Gather(model, train_, batch, &copy_rng);
      h0_.setZero(model.state_dim(), bc);
      prev0_.setZero(cfg.num_points(), bc);
      const nn::Matrix& pred =
          model.ForwardSequence(latents_, state_, config_.seq_len, h0_, prev0_);
      const HeightmapLossValue v =
          HeightmapLoss<nn::Scalar>(pred, target_, cfg.grid.nx, cfg.grid.ny,
                                    config_.loss.edge_weight, &grad_, PixelLossOf(config_.loss));
      loss_sum += v.total * static_cast<double>(pred.cols());
      loss_cols += pred.cols();
      model.ZeroGrad();
      const nn::Matrix& grad_latents = model.BackwardSequence(grad_);
      if (trainable_) model.EncoderBackward(grad_latents);
      AverageGradients(comm, params, &grad_scratch);
      if (o.grad_clip > 0) nn::ClipGradNorm(params, o.grad_clip);
      optimizer.Step();
    }
    double sums[2] = {loss_sum, static_cast<double>(loss_cols)};
    comm.Sum(sums, 2);  // the job's mean training loss
    stats.train_loss = sums[1] > 0 ? sums[0] / sums[1] : 0.0;
    const EdsValMetrics val = Evaluate(model);
    stats.val_loss = val.loss;
    stats.val_mae = val.mae;
    stats.val_rmse = val.rmse;
    const auto save_best = [&] {
      if (comm.is_root()) model.Save(best_file);
    };
    if (FinishEpoch(stats, save_best, plateau, optimizer, clock, on_epoch, stop, &result)) break;
  }
  return result;
}

}  // namespace hmloco::eds
