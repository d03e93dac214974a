#include "perception/eds/conv_decoder.h"

#include "policy/nn/activation.h"
#include "policy/nn/linear.h"

namespace hmloco::eds {

ConvDecoder::ConvDecoder(const ModalityConfig& config, std::mt19937_64& rng) : config_(config) {
  config.Validate("eds." + config.name);
  const int flat = config.conv_channels[3] * config.height_at(4) * config.width_at(4);
  Emplace<nn::Linear>(config.latent_dim, flat, rng);
  linear_macs_ = static_cast<double>(config.latent_dim) * flat;
  Add(nn::MakeActivation(config.activation));
  for (int i = 3; i >= 0; --i) {
    const int out_channels = i == 0 ? config.raw_channels : config.conv_channels[i - 1];
    ups_.push_back(&Emplace<nn::ConvTranspose2d>(
        nn::ConvTranspose2dOptions{.in_channels = config.conv_channels[i],
                                   .out_channels = out_channels,
                                   .out_height = config.height_at(i),
                                   .out_width = config.width_at(i),
                                   .kernel = 3,
                                   .stride = 2,
                                   .padding = 1,
                                   .circular_width = config.circular_width},
        rng));
    if (i > 0) Add(nn::MakeActivation(config.activation));
  }
}

double ConvDecoder::MacsPerImage() const {
  double macs = linear_macs_;
  for (const nn::ConvTranspose2d* up : ups_) macs += up->MacsPerImage();
  return macs;
}

}  // namespace hmloco::eds
