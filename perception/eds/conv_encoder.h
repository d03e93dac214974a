// The per-modality CNN encoder: 4 stride-2 3x3 convolutions (padding 1; circular along the
// width for the LiDAR), each followed by the activation, then flatten -> Linear -> latent.
// Input (C*h*w x batch) in the layout of policy/nn/im2col.h (after PreprocessImages); the
// convolutions' channel-major output is already PyTorch's flatten order, so flatten is free.
// Parameter names follow nn.Sequential: "0." conv, "1" act, "2." conv, ..., "8." the Linear.
#pragma once

#include <random>
#include <string>

#include "perception/eds/eds_config.h"
#include "policy/nn/conv2d.h"
#include "policy/nn/linear.h"
#include "policy/nn/sequential.h"

namespace hmloco::eds {

class ConvEncoder : public nn::Sequential {
 public:
  ConvEncoder(const ModalityConfig& config, std::mt19937_64& rng);
  std::string TypeName() const override { return "ConvEncoder"; }

  const ModalityConfig& config() const { return config_; }
  int in_dim() const { return config_.net_dim(); }
  int latent_dim() const { return config_.latent_dim; }
  int flat_dim() const { return linear_->in_dim(); }
  // Multiply-adds per image of the forward pass.
  double MacsPerImage() const;

 private:
  ModalityConfig config_;
  std::vector<nn::Conv2d*> convs_;
  nn::Linear* linear_ = nullptr;
};

}  // namespace hmloco::eds
