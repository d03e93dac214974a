#include "perception/eds/training/autoencoder_trainer.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "envs/config_error.h"
#include "perception/eds/image_preprocess.h"
#include "perception/eds/modality_images.h"
#include "perception/eds/training/image_corruption.h"
#include "perception/eds/training/train_clock.h"
#include "policy/nn/adam.h"
#include "policy/nn/grad_clip.h"
#include "policy/nn/loss.h"
#include "policy/nn/lr_schedule.h"

namespace hmloco::eds {
namespace {

// Copies (rows x cols) row-major channel 0 of column `col` of a preprocessed batch, back in
// metres.
Eigen::MatrixXf Channel0Metres(const ModalityConfig& m, const nn::Matrix& net, Eigen::Index col) {
  const int h = m.height(), w = m.width();
  Eigen::MatrixXf image(h, w);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image(y, x) = static_cast<float>(net(y * w + x, col) * m.input_scale + m.input_offset);
    }
  }
  return image;
}

}  // namespace

ModalityConfig AutoencoderModality(const AutoencoderTrainConfig& config, const std::string& name,
                                   const DatasetLayout& layout) {
  ModalityConfig m;
  if (name == "depth") {
    m = config.depth;
    m.raw_channels = 1;
  } else if (name == "lidar") {
    m = config.lidar;
    m.raw_channels = config.lidar_mask_channel ? 2 : 1;
  } else {
    throw ConfigError("autoencoder.modality", "must be depth or lidar, got '" + name + "'");
  }
  const ImageChannel& image = ModalityImage(layout, name);
  m.raw_height = image.rows;
  m.raw_width = image.cols;
  m.name = name;
  m.Validate("autoencoder." + name);
  return m;
}

void RawFrames(const ModalityConfig& modality, const SequenceBatch& batch, nn::Matrix* out) {
  const std::vector<std::string>& images = ModalityImages(modality.name);
  const Eigen::Index hw = modality.raw_height * modality.raw_width;
  out->resize(modality.raw_dim(), batch.length);
  for (int c = 0; c < modality.raw_channels; ++c) {
    out->middleRows(c * hw, hw) = batch.Image(images.at(c));
  }
}

AutoencoderTrainer::AutoencoderTrainer(DatasetReader& reader, const std::string& name,
                                       const AutoencoderTrainConfig& config)
    : config_(config),
      modality_(AutoencoderModality(config, name, reader.info().layout)),
      rng_(config.optim.seed) {
  config_.Validate("autoencoder");
  autoencoder_ = std::make_unique<ConvAutoencoder>(modality_, rng_);

  // Train frames: whole episodes, a seeded subset when the split is larger than the cap.
  std::vector<int> episodes = reader.Episodes(DatasetSplit::kTrain);
  std::shuffle(episodes.begin(), episodes.end(), rng_);
  std::vector<int> chosen;
  int64_t frames = 0;
  for (int e : episodes) {
    if (config_.max_train_frames > 0 && frames >= config_.max_train_frames) break;
    chosen.push_back(e);
    frames += reader.EpisodeLength(e);
  }
  std::sort(chosen.begin(), chosen.end());
  if (frames == 0) throw DatasetError(reader.path() + ": the train split has no frames");
  train_episodes_ = static_cast<int>(chosen.size());
  train_raw_.resize(modality_.raw_dim(), frames);
  SequenceBatch batch;
  nn::Matrix raw;
  Eigen::Index col = 0;
  for (int e : chosen) {
    reader.ReadSequence(e, 0, reader.EpisodeLength(e), &batch);
    RawFrames(modality_, batch, &raw);
    train_raw_.middleCols(col, raw.cols()) = raw;
    col += raw.cols();
  }

  // Validation frames: evenly spaced over the split, corrupted once with a fixed seed.
  std::vector<std::pair<int, int>> val;  // (episode, frame) of every validation frame
  for (int e : reader.Episodes(DatasetSplit::kVal)) {
    for (int f = 0; f < reader.EpisodeLength(e); ++f) val.emplace_back(e, f);
  }
  if (val.empty()) throw DatasetError(reader.path() + ": the validation split has no frames");
  const int count = std::min<int>(config_.max_val_frames, static_cast<int>(val.size()));
  nn::Matrix val_raw(modality_.raw_dim(), count);
  for (int k = 0; k < count; ++k) {
    const auto [e, f] = val[static_cast<size_t>(static_cast<int64_t>(k) * val.size() / count)];
    reader.ReadSequence(e, f, 1, &batch);
    RawFrames(modality_, batch, &raw);
    val_raw.col(k) = raw.col(0);
  }
  PreprocessImages(modality_, val_raw, &val_target_);
  std::mt19937_64 val_rng(config_.optim.seed ^ 0x9e3779b97f4a7c15ULL);
  CorruptImages(modality_, config_.corruption, val_rng, &val_raw);
  PreprocessImages(modality_, val_raw, &val_input_);
}

double AutoencoderTrainer::Evaluate(ConvAutoencoder& autoencoder) {
  const Eigen::Index n = val_input_.cols(), b = config_.optim.batch_size;
  double sum = 0.0;
  for (Eigen::Index c0 = 0; c0 < n; c0 += b) {
    const Eigen::Index cols = std::min(b, n - c0);
    batch_in_ = val_input_.middleCols(c0, cols);
    batch_target_ = val_target_.middleCols(c0, cols);
    const nn::Matrix& out = autoencoder.Forward(batch_in_);
    sum += nn::MseLoss(out, batch_target_, nullptr) * static_cast<double>(cols);
  }
  return sum / static_cast<double>(n);
}

std::vector<AutoencoderPreview> AutoencoderTrainer::Preview(ConvAutoencoder& autoencoder,
                                                            int count) {
  std::vector<AutoencoderPreview> previews;
  const Eigen::Index n = val_input_.cols();
  count = static_cast<int>(std::min<Eigen::Index>(count, n));
  for (int k = 0; k < count; ++k) {
    const Eigen::Index col = static_cast<Eigen::Index>(k) * n / count;
    batch_in_ = val_input_.col(col);
    const nn::Matrix& out = autoencoder.Forward(batch_in_);
    previews.push_back({static_cast<int>(col), Channel0Metres(modality_, val_target_, col),
                        Channel0Metres(modality_, val_input_, col),
                        Channel0Metres(modality_, out, 0)});
  }
  return previews;
}

TrainResult AutoencoderTrainer::Train(const std::string& best_file, const EpochCallback& on_epoch,
                                      const std::atomic<bool>* stop) {
  const OptimConfig& o = config_.optim;
  OmpThreads threads(o.threads);
  ConvAutoencoder& ae = *autoencoder_;
  std::vector<nn::Param> params = ae.Parameters();
  nn::AdamW optimizer(params, {.lr = o.lr, .weight_decay = o.weight_decay});
  nn::ReduceLrOnPlateau plateau(
      o.lr, {.factor = o.plateau_factor, .patience = o.plateau_patience, .min_lr = o.min_lr});
  TrainResult result;
  result.initial_val_loss = Evaluate(ae);
  std::vector<Eigen::Index> order(train_raw_.cols());
  std::iota(order.begin(), order.end(), 0);
  TrainClock clock;
  for (int epoch = 1; epoch <= o.epochs; ++epoch) {
    clock.StartEpoch();
    EpochStats stats{.epoch = epoch, .epochs = o.epochs, .lr = optimizer.learning_rate()};
    std::shuffle(order.begin(), order.end(), rng_);
    double loss_sum = 0.0;
    const Eigen::Index n = train_raw_.cols();
    Eigen::Index seen = 0;
    for (Eigen::Index c0 = 0; c0 < n; c0 += o.batch_size) {
      if (stop != nullptr && stop->load()) {
        result.interrupted = true;
        break;
      }
      const Eigen::Index cols = std::min<Eigen::Index>(o.batch_size, n - c0);
      batch_clean_.resize(train_raw_.rows(), cols);
      for (Eigen::Index j = 0; j < cols; ++j) batch_clean_.col(j) = train_raw_.col(order[c0 + j]);
      batch_noisy_ = batch_clean_;
      CorruptImages(modality_, config_.corruption, rng_, &batch_noisy_);
      PreprocessImages(modality_, batch_clean_, &batch_target_);
      PreprocessImages(modality_, batch_noisy_, &batch_in_);
      const nn::Matrix& out = ae.Forward(batch_in_);
      loss_sum += nn::MseLoss(out, batch_target_, &grad_) * static_cast<double>(cols);
      seen += cols;
      optimizer.ZeroGrad();
      ae.Backward(grad_);
      if (o.grad_clip > 0) nn::ClipGradNorm(params, o.grad_clip);
      optimizer.Step();
    }
    stats.train_loss = seen > 0 ? loss_sum / static_cast<double>(seen) : 0.0;
    stats.val_loss = Evaluate(ae);
    if (FinishEpoch(
            stats, [&] { SaveAutoencoder(best_file, ae); }, plateau, optimizer, clock, on_epoch,
            stop, &result)) {
      break;
    }
  }
  return result;
}

}  // namespace hmloco::eds
