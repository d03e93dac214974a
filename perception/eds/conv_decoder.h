// The autoencoder's decoder, the encoder's mirror: Linear (latent -> C4*h4*w4) -> act ->
// 4 ConvTranspose2d (stride 2, kernel 3, padding 1, output sizes of the encoder's stages in
// reverse, circular along the width for the LiDAR), with the activation between them and a
// linear output (the normalized image). Names: "0." Linear, "1" act, "2." up-conv, ...
#pragma once

#include <random>
#include <string>
#include <vector>

#include "perception/eds/eds_config.h"
#include "policy/nn/conv_transpose2d.h"
#include "policy/nn/sequential.h"

namespace hmloco::eds {

class ConvDecoder : public nn::Sequential {
 public:
  ConvDecoder(const ModalityConfig& config, std::mt19937_64& rng);
  std::string TypeName() const override { return "ConvDecoder"; }

  int out_dim() const { return config_.net_dim(); }
  double MacsPerImage() const;

 private:
  ModalityConfig config_;
  std::vector<nn::ConvTranspose2d*> ups_;
  double linear_macs_ = 0;
};

}  // namespace hmloco::eds
