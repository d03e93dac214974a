// 2-D convolution over image batches in the layout of im2col.h: x (C_in*H*W x batch) ->
// y (C_out*H_out*W_out x batch), index c*H*W + y*W + x per column, with
//   H_out = floor((H + 2p - k) / s) + 1,  W_out = floor((W + 2p - k) / s) + 1,
//   y(o, oy, ox) = b(o) + sum_{c,ky,kx} w(o, c, ky, kx) x(c, oy*s - p + ky, ox*s - p + kx),
// zero padding, or wrap-around along the width with circular_width (the LiDAR azimuth).
// It is torch.nn.Conv2d (with padding_mode="circular" applied to the width only).
//
// weight (C_out x C_in*k*k), column c*k*k + ky*k + kx: PyTorch's (C_out, C_in, k, k) flattened
// row-major, so h5py's (C_out, C_in*k*k) dataset reshapes to the torch tensor. bias (C_out x 1).
// Initialization is PyTorch's default (Kaiming-uniform with a = sqrt(5)): weight and bias
// ~ U(-1/sqrt(C_in*k*k), 1/sqrt(C_in*k*k)), drawn weight first (column-major), then bias.
//
// Compute: im2col of the whole batch into one (H_out*W_out*batch x C_in*k*k) patch matrix, then
// GEMMs against the weight (see GemmMode). Backward: dW += G^T P, db += per-channel sums,
// dX = col2im(G W), with G the output gradient as (H_out*W_out*batch x C_out) rows.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "policy/nn/im2col.h"
#include "policy/nn/module.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

struct Conv2dOptions {
  int in_channels = 1;
  int out_channels = 1;
  int height = 1;  // input image size
  int width = 1;
  int kernel = 3;
  int stride = 1;
  int padding = 1;
  bool circular_width = false;
};

// How the patch matrix meets the weight. kBatched: one GEMM (P*B x CKK) x (CKK x C_out), then a
// copy into the channel-major output; kPerImage: one GEMM per image written straight into its
// output column. Both give the same values up to rounding. kPerImage is the default: on this
// machine (one thread) it was 5-10 % faster for the depth encoder at batch 32 (its per-image
// blocks stay in cache) and equal at batch 1.
enum class ConvGemmMode { kBatched, kPerImage };

class Conv2d : public Module {
 public:
  // Throws std::invalid_argument for an invalid geometry (ConvGeometry::Validate).
  Conv2d(const Conv2dOptions& options, std::mt19937_64& rng);

  const Matrix& Forward(const Matrix& x) override;
  const Matrix& Backward(const Matrix& grad_out) override;
  std::vector<Param> Parameters() override;
  std::string TypeName() const override { return "Conv2d"; }

  // The first layer of an encoder fed by images needs no input gradient (skips a GEMM and the
  // col2im); Backward then returns an empty matrix.
  void set_input_grad_enabled(bool enabled) { input_grad_enabled_ = enabled; }
  void set_gemm_mode(ConvGemmMode mode) { gemm_mode_ = mode; }

  const ConvGeometry& geometry() const { return geometry_; }
  int in_channels() const { return geometry_.channels; }
  int out_channels() const { return static_cast<int>(weight_.rows()); }
  int out_height() const { return geometry_.out_height(); }
  int out_width() const { return geometry_.out_width(); }
  int in_dim() const { return geometry_.in_size(); }
  int out_dim() const { return out_channels() * geometry_.out_pixels(); }
  // Multiply-adds per image (for FLOP accounting: 2 flops each, forward only).
  double MacsPerImage() const;

  Matrix& weight() { return weight_; }
  Matrix& bias() { return bias_; }
  Matrix& weight_grad() { return weight_grad_; }
  Matrix& bias_grad() { return bias_grad_; }

 private:
  ConvGeometry geometry_;
  ConvGemmMode gemm_mode_ = ConvGemmMode::kPerImage;
  bool input_grad_enabled_ = true;
  Matrix weight_;        // (C_out x C_in*k*k)
  Matrix bias_;          // (C_out x 1)
  Matrix weight_grad_;   // (C_out x C_in*k*k)
  Matrix bias_grad_;     // (C_out x 1)
  Matrix patches_;       // (P*batch x C_in*k*k), P = H_out*W_out, cached by Forward
  Matrix product_;       // (P*batch x C_out)
  Matrix output_;        // (C_out*P x batch)
  Matrix grad_rows_;     // (P*batch x C_out)
  Matrix grad_patches_;  // (P*batch x C_in*k*k)
  Matrix grad_input_;    // (C_in*H*W x batch)
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
