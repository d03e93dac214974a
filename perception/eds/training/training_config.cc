#include "perception/eds/training/training_config.h"

#include <algorithm>

#include "envs/config_error.h"
#include "policy/nn/activation.h"

namespace hmloco::eds {

void CorruptionConfig::Validate(const std::string& path) const {
  if (!(noise_std >= 0.0)) {
    throw ConfigError(path + ".noise_std", "must be >= 0, got " + std::to_string(noise_std));
  }
  if (!(occlusion_max_share >= 0.0 && occlusion_max_share < 1.0)) {
    throw ConfigError(path + ".occlusion_max_share",
                      "must be in [0, 1), got " + std::to_string(occlusion_max_share));
  }
  if (occlusion_max_rects < 1) {
    throw ConfigError(path + ".occlusion_max_rects",
                      "must be >= 1, got " + std::to_string(occlusion_max_rects));
  }
}

void OptimConfig::Validate(const std::string& path) const {
  if (epochs < 1)
    throw ConfigError(path + ".epochs", "must be >= 1, got " + std::to_string(epochs));
  if (batch_size < 1) {
    throw ConfigError(path + ".batch_size", "must be >= 1, got " + std::to_string(batch_size));
  }
  if (!(lr > 0.0)) throw ConfigError(path + ".lr", "must be positive, got " + std::to_string(lr));
  if (!(weight_decay >= 0.0)) {
    throw ConfigError(path + ".weight_decay", "must be >= 0, got " + std::to_string(weight_decay));
  }
  if (!(grad_clip >= 0.0)) {
    throw ConfigError(path + ".grad_clip", "must be >= 0, got " + std::to_string(grad_clip));
  }
  if (plateau_patience < 0) {
    throw ConfigError(path + ".plateau_patience",
                      "must be >= 0, got " + std::to_string(plateau_patience));
  }
  if (!(plateau_factor > 0.0 && plateau_factor < 1.0)) {
    throw ConfigError(path + ".plateau_factor",
                      "must be in (0, 1), got " + std::to_string(plateau_factor));
  }
  if (!(min_lr >= 0.0)) {
    throw ConfigError(path + ".min_lr", "must be >= 0, got " + std::to_string(min_lr));
  }
  if (threads < 0) {
    throw ConfigError(path + ".threads", "must be >= 0, got " + std::to_string(threads));
  }
}

void AutoencoderTrainConfig::Validate(const std::string& path) const {
  optim.Validate(path);
  corruption.Validate(path + ".corruption");
  // The architecture on a stand-in image size (the dataset's is checked by the trainers).
  for (const ModalityConfig* m : {&depth, &lidar}) {
    ModalityConfig probe = *m;
    probe.name = m == &depth ? "depth" : "lidar";
    probe.raw_channels = 1;
    probe.raw_height = probe.raw_width = std::max(1, probe.downsample) * 64;
    probe.Validate(path + "." + probe.name);
  }
  if (max_train_frames < 0) {
    throw ConfigError(path + ".max_train_frames",
                      "must be >= 0, got " + std::to_string(max_train_frames));
  }
  if (max_val_frames < 1) {
    throw ConfigError(path + ".max_val_frames",
                      "must be >= 1, got " + std::to_string(max_val_frames));
  }
  if (preview_frames < 0) {
    throw ConfigError(path + ".preview_frames",
                      "must be >= 0, got " + std::to_string(preview_frames));
  }
}

void EdsTrainConfig::Validate(const std::string& path) const {
  optim.Validate(path);
  if (seq_len < 1)
    throw ConfigError(path + ".seq_len", "must be >= 1, got " + std::to_string(seq_len));
  if (samples_per_epoch < 0) {
    throw ConfigError(path + ".samples_per_epoch",
                      "must be >= 0, got " + std::to_string(samples_per_epoch));
  }
  if (encode_chunk < 1) {
    throw ConfigError(path + ".encode_chunk", "must be >= 1, got " + std::to_string(encode_chunk));
  }
  if (depth_noise_copies < 0) {
    throw ConfigError(path + ".depth_noise_copies",
                      "must be >= 0, got " + std::to_string(depth_noise_copies));
  }
  if (depth_noise_copies > 0 && finetune_encoders) {
    throw ConfigError(path + ".depth_noise_copies",
                      "needs frozen encoders (finetune_encoders: false): the noisy copies are "
                      "cached latents");
  }
  if (loss.pixel != "mse" && loss.pixel != "l1") {
    throw ConfigError(path + ".loss.pixel", "must be mse or l1, got '" + loss.pixel + "'");
  }
  if (!(loss.edge_weight >= 0.0)) {
    throw ConfigError(path + ".loss.edge_weight",
                      "must be >= 0, got " + std::to_string(loss.edge_weight));
  }
  reconstructor.Validate(path + ".model");
}

}  // namespace hmloco::eds
