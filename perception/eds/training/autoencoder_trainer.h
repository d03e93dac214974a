// Stage 1 of the EDS (docs/design.md, Perception): one modality's symmetric convolutional
// autoencoder (conv_autoencoder.h) trained to reconstruct the clean frame from a corrupted one
// (image_corruption.h) with MSE in the network's normalized units (PreprocessImages), AdamW,
// gradient clipping and ReduceLrOnPlateau on the validation loss.
//
// The train split's frames (a seeded subset of whole episodes above max_train_frames) and
// max_val_frames evenly spaced validation frames are read into memory once. Validation frames
// are corrupted once with a fixed seed, so every epoch (and Evaluate of a loaded model) measures
// the same denoising task. After each epoch the validation loss is computed and the best
// autoencoder so far is written with SaveAutoencoder.
#pragma once

#include <atomic>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "perception/dataset/dataset_reader.h"
#include "perception/eds/conv_autoencoder.h"
#include "perception/eds/training/epoch_log.h"
#include "perception/eds/training/train_clock.h"
#include "perception/eds/training/training_config.h"

namespace hmloco::eds {

// The modality's network config for a dataset: the architecture of config.depth / config.lidar
// with the raw image size (and LiDAR mask channel) of the dataset's layout. Throws ConfigError
// ("autoencoder.<modality>.<field>") for an invalid combination.
ModalityConfig AutoencoderModality(const AutoencoderTrainConfig& config, const std::string& name,
                                   const DatasetLayout& layout);

// Raw frames of `modality` from a read sequence: (raw_dim x length); the LiDAR's optional second
// channel is range_mask.
void RawFrames(const ModalityConfig& modality, const SequenceBatch& batch, nn::Matrix* out);

// One validation frame for a figure, at network resolution, channel 0 in metres (rows x cols).
struct AutoencoderPreview {
  int frame = 0;  // index into the validation frames
  Eigen::MatrixXf clean, input, reconstruction;
};

class AutoencoderTrainer {
 public:
  // modality: "depth" | "lidar". Reads the frames; throws DatasetError naming the file when a
  // split has no frames, ConfigError for bad settings.
  AutoencoderTrainer(DatasetReader& reader, const std::string& modality,
                     const AutoencoderTrainConfig& config);

  // Trains config.optim.epochs epochs, writing the best autoencoder to best_file; on_epoch (may
  // be empty) gets each epoch's stats after validation. When *stop (may be null) becomes true,
  // the current epoch ends after its batch, is validated and reported, and training ends.
  TrainResult Train(const std::string& best_file, const EpochCallback& on_epoch,
                               const std::atomic<bool>* stop = nullptr);

  // Mean MSE of `autoencoder` over the validation frames (their fixed corruption).
  double Evaluate(ConvAutoencoder& autoencoder);
  // Up to `count` evenly spaced validation frames through `autoencoder`.
  std::vector<AutoencoderPreview> Preview(ConvAutoencoder& autoencoder, int count);

  ConvAutoencoder& autoencoder() { return *autoencoder_; }
  const ModalityConfig& modality() const { return modality_; }
  int num_train_frames() const { return static_cast<int>(train_raw_.cols()); }
  int num_val_frames() const { return static_cast<int>(val_input_.cols()); }
  int num_train_episodes() const { return train_episodes_; }

 private:
  AutoencoderTrainConfig config_;
  ModalityConfig modality_;
  std::mt19937_64 rng_;
  std::unique_ptr<ConvAutoencoder> autoencoder_;
  int train_episodes_ = 0;
  nn::Matrix train_raw_;   // (raw_dim x train frames) clean
  nn::Matrix val_input_;   // (net_dim x val frames) corrupted, preprocessed
  nn::Matrix val_target_;  // (net_dim x val frames) clean, preprocessed
  nn::Matrix batch_clean_, batch_noisy_, batch_in_, batch_target_, grad_;  // per batch
};

}  // namespace hmloco::eds
