// Stage 2 of the EDS (docs/design.md, Perception): the recurrent reconstructor of EdsModel trained
// with BPTT on windows of seq_len consecutive frames sampled within train episodes
// (SequenceSampler), against the ground-truth heightmap (loss: edge_loss.h HeightmapLoss), with
// AdamW, gradient clipping and ReduceLrOnPlateau on the validation loss; the best model (by
// validation loss) is written with EdsModel::Save after each improving epoch.
//
// Every window starts from h0 = 0 and a previous prediction of 0 m, as an episode start does at
// inference. The model's normalization is computed from the train split before training: state
// mean / std per feature (std floored at kMinStateStd) and height offset / scale = mean / std of
// all ground-truth cells.
//
// Encoders: with an autoencoder file for every used modality and finetune_encoders false they
// are loaded and frozen; every frame of the train and validation splits is encoded once (in
// chunks of encode_chunk) and training runs on the cached latents. Otherwise the encoders train
// with the reconstructor (EncoderBackward), frames are read from the file per batch. A used
// modality without an autoencoder file starts from random weights and is then trained: frozen
// random encoders would be pointless (the constructor records a warning for the caller).
// With eds.depth_noise_copies = K > 0 the train split's depth is encoded K times, each frame with
// its own draw of the camera's stereo noise (seeded by optim.seed, episode and copy), and every
// training window reads one copy drawn at random; the validation split is encoded once, noisy.
//
// Data-parallel (a Communicator of several ranks, as PPO's: policy/communicator.h): every rank
// draws its own windows (the sampler seeded per rank), optim.batch_size is the job's batch split
// evenly over the ranks, gradients are averaged before clipping, and every rank validates on the
// whole validation split (the same parameters give the same figures), so all ranks keep the
// same parameters and learning rate; rank 0 alone writes the best model.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "envs/random.h"
#include "envs/sensors/sensor_config.h"
#include "perception/dataset/dataset_reader.h"
#include "policy/communicator.h"
#include "perception/eds/eds_model.h"
#include "perception/eds/training/epoch_log.h"
#include "perception/eds/training/train_clock.h"
#include "perception/eds/training/training_config.h"

namespace hmloco::eds {

inline constexpr double kMinStateStd = 1e-2;

struct EdsTrainInputs {
  bool use_depth = true, use_lidar = true;
  std::string depth_autoencoder, lidar_autoencoder;  // empty: the encoder starts from scratch
  // The recording camera's noise model and range, read with eds.depth_noise_copies > 0 (the
  // caller takes them from the dataset's sensors_config).
  DepthNoiseConfig depth_noise;
  double depth_max_range = 0.0;  // m (sensors.depth.max_range)
};

struct EdsValMetrics {
  double loss = 0;  // the training objective (MSE + edge term)
  double mse = 0;   // m^2
  double mae = 0;   // m
  double rmse = 0;  // m
  int64_t frames = 0;
};

class EdsTrainer {
 public:
  // Builds the EdsConfig (modality architectures from the autoencoder files, else from
  // architecture.depth / .lidar; the grid from the dataset; the normalization from the train
  // split) and the model, and caches the data. Throws DatasetError naming the file (no window of
  // seq_len frames in a split), std::runtime_error naming an autoencoder file that does not
  // match the dataset, ConfigError for bad settings.
  EdsTrainer(DatasetReader& reader, const EdsTrainInputs& inputs, const EdsTrainConfig& config,
             const AutoencoderTrainConfig& architecture);

  // As AutoencoderTrainer::Train: the best model by validation loss to best_file, on_epoch after
  // each validation, *stop (may be null) ends training after the current batch's epoch (on any
  // rank: the ranks stop together). `comm` (null: one process) makes it one rank of a job.
  TrainResult Train(const std::string& best_file, const EpochCallback& on_epoch,
                       const std::atomic<bool>* stop = nullptr, Communicator* comm = nullptr);
  // The validation windows (non-overlapping seq_len windows from each episode's start) through
  // `model`, e.g. a model loaded from the best file.
  EdsValMetrics Evaluate(EdsModel& model);

  EdsModel& model() { return *model_; }
  bool encoders_trainable() const { return trainable_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  int64_t num_train_frames() const { return train_.frames; }
  int num_val_windows() const { return static_cast<int>(val_windows_.size()); }

 private:
  // One split's per-frame data, episodes concatenated in split order.
  struct SplitCache {
    std::vector<int64_t> offset;  // (num_episodes) first column of each episode; -1 = not here
    int64_t frames = 0;
    nn::Matrix state;      // (15 x frames) raw
    nn::Matrix heightmap;  // (num_points x frames) metres
    int copies = 1;        // latent copies (noisy depth encodings); copy k at columns k*frames
    nn::Matrix latents;    // (latent_total x copies*frames) frozen encoders only
  };
  // noisy_copies > 0: the depth encoder's latents that many times, each with the camera noise
  // drawn from streams of noise_seed.
  void ReadSplit(DatasetSplit split, const std::vector<ConvEncoder*>& encoders, int noisy_copies,
                 uint64_t noise_seed, SplitCache* out);
  // Assembles windows (step-major: column t*B + b) into latents_/state_/target_; encodes raw
  // frames with `model` when the encoders are not frozen. Each window reads a latent copy drawn
  // from copy_rng (null: copy 0).
  void Gather(EdsModel& model, const SplitCache& cache, const std::vector<SequenceWindow>& windows,
              Rng* copy_rng = nullptr);

  DatasetReader& reader_;
  EdsTrainConfig config_;
  EdsTrainInputs inputs_;
  bool trainable_ = false;
  std::vector<std::string> warnings_;
  std::unique_ptr<EdsModel> model_;
  SplitCache train_, val_;
  std::vector<SequenceWindow> val_windows_;
  SequenceBatch read_;
  nn::Matrix depth_raw_, lidar_raw_, frame_raw_;  // (raw_dim x T*B) trainable encoders
  nn::Matrix latents_, state_, target_, h0_, prev0_, grad_;
};

}  // namespace hmloco::eds
