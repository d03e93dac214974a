// The symmetric convolutional autoencoder of one modality (stage 1 of the EDS): ConvEncoder ->
// latent -> ConvDecoder, no skip connections. Input and reconstruction are the preprocessed
// images (PreprocessImages), (net_dim x batch). Parameters are "encoder.<name>" and
// "decoder.<name>".
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "perception/eds/conv_decoder.h"
#include "perception/eds/conv_encoder.h"
#include "policy/nn/module.h"

namespace hmloco::eds {

class ConvAutoencoder : public nn::Module {
 public:
  ConvAutoencoder(const ModalityConfig& config, std::mt19937_64& rng);

  const nn::Matrix& Forward(const nn::Matrix& x) override;
  const nn::Matrix& Backward(const nn::Matrix& grad_out) override;
  std::vector<nn::Param> Parameters() override;
  std::string TypeName() const override { return "ConvAutoencoder"; }

  // The latent of the last Forward (latent_dim x batch).
  const nn::Matrix& latent() const { return *latent_; }
  const ModalityConfig& config() const { return encoder_.config(); }
  ConvEncoder& encoder() { return encoder_; }
  ConvDecoder& decoder() { return decoder_; }

 private:
  ConvEncoder encoder_;
  ConvDecoder decoder_;
  const nn::Matrix* latent_ = nullptr;
};

// Writes the autoencoder to `file` (written to file + ".tmp", then renamed): root attributes
// format "hmloco-eds-autoencoder", format_version, the modality's attributes (eds_io.h), groups
// "encoder" and "decoder" (nn::SaveParameters).
void SaveAutoencoder(const std::string& file, ConvAutoencoder& autoencoder);
// Rebuilds the autoencoder from its file alone. Throws std::runtime_error naming the file.
std::unique_ptr<ConvAutoencoder> LoadAutoencoder(const std::string& file);

}  // namespace hmloco::eds
