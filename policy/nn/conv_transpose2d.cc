#include "policy/nn/conv_transpose2d.h"

#include <cmath>
#include <stdexcept>

#include "policy/nn/init.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

ConvTranspose2d::ConvTranspose2d(const ConvTranspose2dOptions& o, std::mt19937_64& rng) {
  geometry_ = {.channels = o.out_channels,
               .height = o.out_height,
               .width = o.out_width,
               .kernel = o.kernel,
               .stride = o.stride,
               .padding = o.padding,
               .circular_width = o.circular_width};
  geometry_.Validate("ConvTranspose2d");
  if (o.in_channels <= 0) {
    throw std::invalid_argument("ConvTranspose2d: in_channels must be positive, got " +
                                std::to_string(o.in_channels));
  }
  const int fan_in = geometry_.patch_size();  // C_out*k*k, as torch computes it
  const double bound = 1.0 / std::sqrt(static_cast<double>(fan_in));
  weight_.resize(o.in_channels, fan_in);
  bias_.resize(o.out_channels, 1);
  FillUniform(weight_, bound, rng);
  FillUniform(bias_, bound, rng);
  weight_grad_.setZero(o.in_channels, fan_in);
  bias_grad_.setZero(o.out_channels, 1);
}

int ConvTranspose2d::output_padding_height() const {
  const ConvGeometry& g = geometry_;
  return g.height - ((g.out_height() - 1) * g.stride - 2 * g.padding + g.kernel);
}

int ConvTranspose2d::output_padding_width() const {
  const ConvGeometry& g = geometry_;
  return g.width - ((g.out_width() - 1) * g.stride - 2 * g.padding + g.kernel);
}

double ConvTranspose2d::MacsPerImage() const {
  return static_cast<double>(geometry_.out_pixels()) * geometry_.patch_size() * in_channels();
}

const Matrix& ConvTranspose2d::Forward(const Matrix& x) {
  if (x.rows() != in_dim()) {
    throw std::invalid_argument("ConvTranspose2d::Forward: input has " + std::to_string(x.rows()) +
                                " rows, expected " + std::to_string(in_dim()) + " (adjoint of " +
                                geometry_.ToString() + ")");
  }
  const int batch = static_cast<int>(x.cols());
  ChannelsToRows(x, in_channels(), geometry_.out_pixels(), &input_rows_);
  patches_.resize(input_rows_.rows(), weight_.cols());
  patches_.noalias() = input_rows_ * weight_;
  Col2Im(geometry_, patches_, batch, &output_);
  const Eigen::Index plane = static_cast<Eigen::Index>(geometry_.height) * geometry_.width;
  for (int c = 0; c < out_channels(); ++c) {
    output_.middleRows(c * plane, plane).array() += bias_(c, 0);
  }
  return output_;
}

const Matrix& ConvTranspose2d::Backward(const Matrix& grad_out) {
  const int pixels = geometry_.height * geometry_.width;
  AddChannelSums(grad_out, out_channels(), pixels, &bias_grad_);
  Im2Col(geometry_, grad_out, &grad_patches_);
  weight_grad_.noalias() += input_rows_.transpose() * grad_patches_;
  grad_rows_.resize(grad_patches_.rows(), in_channels());
  grad_rows_.noalias() = grad_patches_ * weight_.transpose();
  RowsToChannels(grad_rows_, in_channels(), geometry_.out_pixels(), nullptr, &grad_input_);
  return grad_input_;
}

std::vector<Param> ConvTranspose2d::Parameters() {
  const ConvGeometry& g = geometry_;
  std::vector<std::pair<std::string, int>> settings = ConvSettings(g);
  settings.emplace_back("output_padding_height", output_padding_height());
  settings.emplace_back("output_padding_width", output_padding_width());
  return {{"weight", &weight_, &weight_grad_, {in_channels(), out_channels(), g.kernel, g.kernel},
           settings},
          {"bias", &bias_, &bias_grad_, {out_channels()}}};
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
