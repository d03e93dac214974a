// The EDS heightmap reconstructor (docs/design.md, Perception) for training and inference.
//
//   frames -> PreprocessImages -> ConvEncoder per used modality -> latents (latent_total)
//   [latents; (state - mean) / std; previous prediction (normalized)]   (fusion_input_dim)
//     -> Linear + LayerNorm (fusion_dim) -> stacked GRU (gru_layers x gru_hidden)
//     -> Linear -> act -> Linear -> heightmap (num_points), in metres after
//        h = out * height_scale + height_offset.
//
// Sequences use the step-major layout of policy/nn/gru.h: a batch of B sequences of T frames is
// (dim x T*B), columns [t*B, (t+1)*B) are step t. The previous prediction fed to step t is the
// model's own output of step t-1 (prev0 at t = 0), used as a constant input: gradients flow
// through the GRU state across time (BPTT) but not through the fed-back prediction, so
// BackwardSequence is exact for that detached graph. An episode start is h0 = 0 and prev0 = 0 m.
//
// Encoders are frozen by default (stage 2 on pretrained encoders): Parameters() then holds the
// reconstructor only, and a trainer may encode every frame once (Encode, in chunks) and train
// on the latents. With set_encoders_trainable(true) the encoders' parameters are included and
// EncoderBackward takes BackwardSequence's latent gradient to the last Encode's frames.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "perception/eds/conv_encoder.h"
#include "perception/eds/eds_config.h"
#include "policy/nn/gru.h"
#include "policy/nn/layer_norm.h"
#include "policy/nn/linear.h"
#include "policy/nn/mlp.h"

namespace hmloco::eds {

using nn::Matrix;

class EdsModel {
 public:
  // Validates the config (ConfigError) and initializes all weights from seed.
  EdsModel(const EdsConfig& config, uint64_t seed);

  // Frames -> latents (latent_total x N): rows [0, depth latent) from depth (depth.raw_dim x N),
  // then the LiDAR's from lidar (lidar.raw_dim x N). A modality that is not used may be null.
  const Matrix& Encode(const Matrix* depth, const Matrix* lidar);
  // grad_latents (latent_total x N) of the last Encode, into the encoders' parameter gradients.
  void EncoderBackward(const Matrix& grad_latents);

  // latents (latent_total x T*B), state (state_dim x T*B, raw), h0 (state_dim() x B),
  // prev0 (num_points x B, metres) -> predictions (num_points x T*B, metres).
  const Matrix& ForwardSequence(const Matrix& latents, const Matrix& state, int steps,
                                const Matrix& h0, const Matrix& prev0);
  // grad_pred: dLoss/dprediction (num_points x T*B, per metre) of the last ForwardSequence.
  // Accumulates the reconstructor's gradients; returns dLoss/dlatents (latent_total x T*B).
  const Matrix& BackwardSequence(const Matrix& grad_pred);
  // GRU state after the last ForwardSequence (state_dim() x B) and dLoss/dh0 after Backward.
  const Matrix& final_state() { return gru_->final_state(); }
  const Matrix& grad_h0() const { return gru_->grad_h0(); }

  // Inference, one frame per column for E envs: advances gru_state (state_dim() x E) and
  // overwrites prev (num_points x E, metres; in: the last prediction, out: this one). No
  // caching beyond the layers' own; allocates only when E changes. Returns *prev.
  const Matrix& Step(const Matrix* depth, const Matrix* lidar, const Matrix& state,
                     Matrix* gru_state, Matrix* prev);

  // Trainable parameters: "fusion_linear.", "fusion_norm.", "gru.", "head." and, when the
  // encoders are trainable, "depth_encoder." / "lidar_encoder.".
  std::vector<nn::Param> Parameters();
  void ZeroGrad();
  void set_encoders_trainable(bool trainable) { encoders_trainable_ = trainable; }
  bool encoders_trainable() const { return encoders_trainable_; }

  // Copies the encoder weights of a saved autoencoder (conv_autoencoder.h) of a used modality;
  // throws std::runtime_error naming the file when its architecture differs from the config's.
  void LoadEncoderFromAutoencoder(const std::string& autoencoder_file);

  // File: root attributes format "hmloco-eds-model", format_version, use_depth, use_lidar,
  // state_dim, grid_nx, grid_ny, height_offset, height_scale, fusion_dim, gru_hidden,
  // gru_layers, head_hidden, head_activation; vectors state_mean, state_std; groups
  // depth_encoder / lidar_encoder (modality attributes + parameters), fusion_linear,
  // fusion_norm, gru (weight_ih_l0, ...), head. Written to file + ".tmp", then renamed.
  void Save(const std::string& file);
  // Rebuilds the model from its file alone; errors (missing file, wrong format, missing
  // dataset, wrong shape) throw std::runtime_error naming the file.
  static std::unique_ptr<EdsModel> Load(const std::string& file);

  const EdsConfig& config() const { return config_; }
  int state_dim() const { return gru_->state_dim(); }  // GRU state rows (layers x hidden)
  int num_points() const { return config_.num_points(); }
  ConvEncoder* depth_encoder() { return depth_encoder_.get(); }
  ConvEncoder* lidar_encoder() { return lidar_encoder_.get(); }
  nn::Gru& gru() { return *gru_; }
  // Multiply-adds per frame: encoders, and the reconstructor (fusion + GRU + head).
  double EncoderMacsPerFrame() const;
  double ReconstructorMacsPerFrame() const;

 private:
  EdsConfig config_;
  bool encoders_trainable_ = false;
  std::unique_ptr<ConvEncoder> depth_encoder_, lidar_encoder_;  // null when not used
  std::unique_ptr<nn::Linear> fusion_linear_;
  std::unique_ptr<nn::LayerNorm> fusion_norm_;
  std::unique_ptr<nn::Gru> gru_;
  std::unique_ptr<nn::Mlp> head_;
  nn::Vector state_mean_, state_inv_std_;  // (state_dim)

  Matrix depth_net_, lidar_net_;  // (net_dim x N) preprocessed frames
  Matrix latents_;                // (latent_total x N)
  Matrix fusion_in_;              // (fusion_input_dim x T*B)
  Matrix step_in_;                // (fusion_input_dim x B)
  Matrix step_hidden_;            // (gru_hidden x B)
  Matrix pred_norm_;              // (num_points x T*B) network outputs
  Matrix pred_;                   // (num_points x T*B) metres
  Matrix gru_out_;                // (gru_hidden x T*B)
  Matrix grad_norm_;              // (num_points x T*B)
  Matrix grad_latents_;           // (latent_total x T*B)
  Matrix grad_part_;              // (latent_dim x N) one encoder's share
  int steps_ = 0, batch_ = 0;
};

}  // namespace hmloco::eds
