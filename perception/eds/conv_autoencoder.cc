#include "perception/eds/conv_autoencoder.h"

#include <stdexcept>

#include "perception/eds/eds_io.h"
#include "policy/nn/hdf5_file_image.h"
#include "policy/nn/hdf5_io.h"

namespace hmloco::eds {

ConvAutoencoder::ConvAutoencoder(const ModalityConfig& config, std::mt19937_64& rng)
    : encoder_(config, rng), decoder_(config, rng) {}

const nn::Matrix& ConvAutoencoder::Forward(const nn::Matrix& x) {
  latent_ = &encoder_.Forward(x);
  return decoder_.Forward(*latent_);
}

const nn::Matrix& ConvAutoencoder::Backward(const nn::Matrix& grad_out) {
  return encoder_.Backward(decoder_.Backward(grad_out));
}

std::vector<nn::Param> ConvAutoencoder::Parameters() {
  std::vector<nn::Param> params;
  for (nn::Param p : encoder_.Parameters()) {
    p.name = "encoder." + p.name;
    params.push_back(p);
  }
  for (nn::Param p : decoder_.Parameters()) {
    p.name = "decoder." + p.name;
    params.push_back(p);
  }
  return params;
}

void SaveAutoencoder(const std::string& file, ConvAutoencoder& autoencoder) {
  nn::WriteHdf5FileAtomically(file, "autoencoder", [&](H5::H5File& h5) {
    WriteFormat(h5, kAutoencoderFormat);
    WriteModalityAttributes(h5, autoencoder.config());
    H5::Group encoder = h5.createGroup("encoder");
    nn::SaveParameters(encoder, autoencoder.encoder());
    H5::Group decoder = h5.createGroup("decoder");
    nn::SaveParameters(decoder, autoencoder.decoder());
  });
}

std::unique_ptr<ConvAutoencoder> LoadAutoencoder(const std::string& file) {
  H5::H5File h5 = OpenForRead(file);
  CheckFormat(h5, kAutoencoderFormat, file);
  const ModalityConfig config = ReadModalityAttributes(h5, file);
  std::mt19937_64 rng(0);
  auto autoencoder = std::make_unique<ConvAutoencoder>(config, rng);
  for (const char* name : {"encoder", "decoder"}) {
    if (!h5.nameExists(name)) throw std::runtime_error(file + ": missing group '" + name + "'");
  }
  nn::LoadParameters(h5.openGroup("encoder"), autoencoder->encoder(), file);
  nn::LoadParameters(h5.openGroup("decoder"), autoencoder->decoder(), file);
  return autoencoder;
}

}  // namespace hmloco::eds
