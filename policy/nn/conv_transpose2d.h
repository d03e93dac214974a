// Transposed 2-D convolution (the decoder's up-sampling layer): the adjoint of a Conv2d that
// maps an out_height x out_width image of out_channels to the input's size, plus a bias.
// x (C_in*h*w x batch) -> y (C_out*H*W x batch), layout of im2col.h, with (h, w) the size that
// Conv2d(k, s, p) makes of (H, W):
//   h = floor((H + 2p - k) / s) + 1,  w = floor((W + 2p - k) / s) + 1,
//   y(o, Y, X) = b(o) + sum over (c, iy, ix, ky, kx) with iy*s - p + ky = Y, ix*s - p + kx = X
//                of w(c, o, ky, kx) x(c, iy, ix)   (X wrapping around with circular_width).
// This is torch.nn.ConvTranspose2d(C_in, C_out, k, s, p, output_padding) with
// output_padding = H - ((h - 1) s - 2p + k) (0 <= output_padding < s): giving the output size
// instead of output_padding makes a decoder the exact mirror of its encoder (120 -> 60 -> 30 ->
// 15 -> 8 back to 8 -> 15 -> 30 -> 60 -> 120), and with circular_width it is the adjoint of the
// circular convolution, so the azimuth seam is treated the same on both sides.
//
// Chosen over nearest up-sampling + convolution: it is the exact adjoint of the encoder's layer
// (same im2col kernels), has no odd-size cropping, and costs one GEMM of the same size.
//
// weight (C_in x C_out*k*k), column o*k*k + ky*k + kx: PyTorch's (C_in, C_out, k, k) flattened.
// bias (C_out x 1). Initialization as PyTorch: U(-1/sqrt(C_out*k*k), 1/sqrt(C_out*k*k)) for
// weight (column-major) then bias.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "policy/nn/im2col.h"
#include "policy/nn/module.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

struct ConvTranspose2dOptions {
  int in_channels = 1;
  int out_channels = 1;
  int out_height = 1;  // output image size; the input size follows (see above)
  int out_width = 1;
  int kernel = 3;
  int stride = 2;
  int padding = 1;
  bool circular_width = false;
};

class ConvTranspose2d : public Module {
 public:
  // Throws std::invalid_argument for an invalid geometry.
  ConvTranspose2d(const ConvTranspose2dOptions& options, std::mt19937_64& rng);

  const Matrix& Forward(const Matrix& x) override;
  const Matrix& Backward(const Matrix& grad_out) override;
  std::vector<Param> Parameters() override;
  std::string TypeName() const override { return "ConvTranspose2d"; }

  // Geometry of the adjoint convolution (its input is this layer's output).
  const ConvGeometry& geometry() const { return geometry_; }
  int in_channels() const { return static_cast<int>(weight_.rows()); }
  int out_channels() const { return geometry_.channels; }
  int in_height() const { return geometry_.out_height(); }
  int in_width() const { return geometry_.out_width(); }
  int in_dim() const { return in_channels() * geometry_.out_pixels(); }
  int out_dim() const { return geometry_.in_size(); }
  // PyTorch's output_padding along height / width.
  int output_padding_height() const;
  int output_padding_width() const;
  double MacsPerImage() const;

  Matrix& weight() { return weight_; }
  Matrix& bias() { return bias_; }

 private:
  ConvGeometry geometry_;
  Matrix weight_;        // (C_in x C_out*k*k)
  Matrix bias_;          // (C_out x 1)
  Matrix weight_grad_;   // (C_in x C_out*k*k)
  Matrix bias_grad_;     // (C_out x 1)
  Matrix input_rows_;    // (h*w*batch x C_in), cached by Forward
  Matrix patches_;       // (h*w*batch x C_out*k*k)
  Matrix output_;        // (C_out*H*W x batch)
  Matrix grad_patches_;  // (h*w*batch x C_out*k*k)
  Matrix grad_rows_;     // (h*w*batch x C_in)
  Matrix grad_input_;    // (C_in*h*w x batch)
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
