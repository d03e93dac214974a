#include "perception/eds/conv_encoder.h"

#include "policy/nn/activation.h"

namespace hmloco::eds {

ConvEncoder::ConvEncoder(const ModalityConfig& config, std::mt19937_64& rng) : config_(config) {
  config.Validate("eds." + config.name);
  int channels = config.raw_channels;
  for (int i = 0; i < 4; ++i) {
    nn::Conv2d& conv =
        Emplace<nn::Conv2d>(nn::Conv2dOptions{.in_channels = channels,
                                              .out_channels = config.conv_channels[i],
                                              .height = config.height_at(i),
                                              .width = config.width_at(i),
                                              .kernel = 3,
                                              .stride = 2,
                                              .padding = 1,
                                              .circular_width = config.circular_width},
                            rng);
    convs_.push_back(&conv);
    Add(nn::MakeActivation(config.activation));
    channels = config.conv_channels[i];
  }
  convs_.front()->set_input_grad_enabled(false);  // images need no gradient
  linear_ = &Emplace<nn::Linear>(convs_.back()->out_dim(), config.latent_dim, rng);
}

double ConvEncoder::MacsPerImage() const {
  double macs = static_cast<double>(linear_->in_dim()) * linear_->out_dim();
  for (const nn::Conv2d* conv : convs_) macs += conv->MacsPerImage();
  return macs;
}

}  // namespace hmloco::eds
