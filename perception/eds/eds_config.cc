#include "perception/eds/eds_config.h"

#include "envs/config_error.h"
#include "policy/nn/activation.h"

namespace hmloco::eds {
namespace {

int ConvOut(int s) { return (s + 2 * 1 - 3) / 2 + 1; }

}  // namespace

int ModalityConfig::height_at(int i) const {
  int s = height();
  for (int k = 0; k < i; ++k) s = ConvOut(s);
  return s;
}

int ModalityConfig::width_at(int i) const {
  int s = width();
  for (int k = 0; k < i; ++k) s = ConvOut(s);
  return s;
}

void ModalityConfig::Validate(const std::string& path) const {
  if (name != "depth" && name != "lidar") {
    throw ConfigError(path + ".name", "must be depth or lidar, got '" + name + "'");
  }
  if (raw_channels <= 0 || raw_channels > 2) {
    throw ConfigError(path + ".raw_channels",
                      "must be 1 or 2, got " + std::to_string(raw_channels));
  }
  if (downsample <= 0 || raw_height % downsample != 0 || raw_width % downsample != 0) {
    throw ConfigError(path + ".downsample",
                      std::to_string(downsample) + " must divide the image size " +
                          std::to_string(raw_height) + " x " + std::to_string(raw_width));
  }
  if (height() < 3 || width() < 3) {
    throw ConfigError(path + ".raw_height", "image " + std::to_string(height()) + " x " +
                                                std::to_string(width()) +
                                                " is too small for the encoder");
  }
  if (!(input_scale > 0.0)) {
    throw ConfigError(path + ".input_scale",
                      "must be positive, got " + std::to_string(input_scale));
  }
  if (conv_channels.size() != 4) {
    throw ConfigError(path + ".conv_channels", "needs 4 entries (4 strided convolutions), got " +
                                                   std::to_string(conv_channels.size()));
  }
  for (int c : conv_channels) {
    if (c <= 0) throw ConfigError(path + ".conv_channels", "entries must be positive");
  }
  if (latent_dim <= 0) {
    throw ConfigError(path + ".latent_dim", "must be positive, got " + std::to_string(latent_dim));
  }
  if (!nn::IsActivationName(activation) || activation == "identity") {
    throw ConfigError(path + ".activation", "unknown activation '" + activation + "'");
  }
}

ModalityConfig DefaultDepthConfig() {
  return {.name = "depth",
          .raw_channels = 1,
          .raw_height = 120,
          .raw_width = 160,
          .input_offset = 1.5,
          .input_scale = 1.5};
}

ModalityConfig DefaultLidarConfig(bool with_mask) {
  return {.name = "lidar",
          .raw_channels = with_mask ? 2 : 1,
          .raw_height = 40,
          .raw_width = 276,
          .circular_width = true,
          .input_offset = 1.6,
          .input_scale = 1.4};
}

int EdsConfig::latent_total() const {
  return (use_depth ? depth.latent_dim : 0) + (use_lidar ? lidar.latent_dim : 0);
}

void EdsConfig::Validate() const {
  if (!use_depth && !use_lidar) {
    throw ConfigError("eds.modalities", "at least one of depth and lidar must be used");
  }
  if (use_depth) depth.Validate("eds.depth");
  if (use_lidar) lidar.Validate("eds.lidar");
  if (state_dim < 0) {
    throw ConfigError("eds.state_dim", "must be >= 0, got " + std::to_string(state_dim));
  }
  if (!state_mean.empty() && static_cast<int>(state_mean.size()) != state_dim) {
    throw ConfigError("eds.state_mean", "has " + std::to_string(state_mean.size()) +
                                            " entries, expected " + std::to_string(state_dim));
  }
  if (!state_std.empty() && static_cast<int>(state_std.size()) != state_dim) {
    throw ConfigError("eds.state_std", "has " + std::to_string(state_std.size()) +
                                           " entries, expected " + std::to_string(state_dim));
  }
  for (double s : state_std) {
    if (!(s > 0.0)) throw ConfigError("eds.state_std", "entries must be positive");
  }
  if (grid.nx <= 0 || grid.ny <= 0) {
    throw ConfigError("eds.grid_nx", "grid must be positive, got " + std::to_string(grid.nx) +
                                         " x " + std::to_string(grid.ny));
  }
  if (!(height_scale > 0.0)) {
    throw ConfigError("eds.height_scale", "must be positive, got " + std::to_string(height_scale));
  }
  reconstructor.Validate("eds");
}

void ReconstructorConfig::Validate(const std::string& path) const {
  if (fusion_dim < 1) throw ConfigError(path + ".fusion_dim", "must be >= 1");
  if (gru_hidden < 1) throw ConfigError(path + ".gru_hidden", "must be >= 1");
  if (gru_layers < 1) throw ConfigError(path + ".gru_layers", "must be >= 1");
  if (head_hidden < 1) throw ConfigError(path + ".head_hidden", "must be >= 1");
  if (!nn::IsActivationName(head_activation) || head_activation == "identity") {
    throw ConfigError(path + ".head_activation", "unknown activation '" + head_activation + "'");
  }
}

}  // namespace hmloco::eds
