// Image layout and the im2col/col2im kernels shared by Conv2d and ConvTranspose2d.
//
// Image batches follow the library's column convention: a batch of C x H x W images is a
// (C*H*W x batch) matrix, one image per column, stored channel-major then row-major:
//   index(c, y, x) = c*H*W + y*W + x,
// the order of a row-major (C, H, W) array (PyTorch's NCHW per sample, h5py's (N, H, W) frames).
//
// A convolution with kernel k, stride s and padding p maps H x W to
//   H_out = floor((H + 2p - k) / s) + 1,  W_out = floor((W + 2p - k) / s) + 1.
// Zero padding on both axes, or (circular_width) wrap-around along the width, for images whose
// columns are an angle (the LiDAR azimuth): x = -1 reads column W - 1 and x = W reads column 0.
//
// The patch matrix of a batch is (H_out*W_out*batch x C*k*k): row b*H_out*W_out + oy*W_out + ox
// is the patch under output pixel (oy, ox) of image b, column c*k*k + ky*k + kx its element
// (c, oy*s - p + ky, ox*s - p + kx). Its columns are contiguous runs over output pixels, so the
// fill reads input rows with stride s, and a per-image block times W^T (C*k*k x C_out) is the
// output image in the channel-major layout above.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

struct ConvGeometry {
  int channels = 1;  // input channels
  int height = 1, width = 1;
  int kernel = 3, stride = 1, padding = 0;
  bool circular_width = false;

  int out_height() const { return (height + 2 * padding - kernel) / stride + 1; }
  int out_width() const { return (width + 2 * padding - kernel) / stride + 1; }
  int in_size() const { return channels * height * width; }
  int out_pixels() const { return out_height() * out_width(); }
  int patch_size() const { return channels * kernel * kernel; }
  // Throws std::invalid_argument (prefixed by `who`) for non-positive sizes, padding >= kernel,
  // an empty output, or circular padding wider than the image.
  void Validate(const std::string& who) const;
  std::string ToString() const;
};

// The geometry a model file records beside a convolution weight (Param::settings): kernel_size,
// stride, padding, circular_width (0 / 1).
std::vector<std::pair<std::string, int>> ConvSettings(const ConvGeometry& g);

// images (in_size x batch) -> *patches (out_pixels*batch x patch_size), resized.
void Im2Col(const ConvGeometry& g, const Matrix& images, Matrix* patches);

// The adjoint of Im2Col: *images (in_size x batch) = sum of patch entries scattered back to the
// pixels they were read from (resized and overwritten).
void Col2Im(const ConvGeometry& g, const Matrix& patches, int batch, Matrix* images);

// x (channels*pixels x batch) -> *rows (pixels*batch x channels): rows(b*pixels + p, c) =
// x(c*pixels + p, b). Turns images into the stacked per-pixel rows that a GEMM with a
// (channels x n) matrix consumes.
void ChannelsToRows(const Matrix& x, int channels, int pixels, Matrix* rows);

// The inverse of ChannelsToRows, plus an optional per-channel bias (channels x 1, may be null):
// *x (channels*pixels x batch)(c*pixels + p, b) = rows(b*pixels + p, c) + bias(c).
void RowsToChannels(const Matrix& rows, int channels, int pixels, const Matrix* bias, Matrix* x);

// Per-channel sums of x (channels*pixels x batch) added to *sums (channels x 1).
void AddChannelSums(const Matrix& x, int channels, int pixels, Matrix* sums);

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
